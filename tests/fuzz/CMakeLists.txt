# libFuzzer targets; configure with clang and -DSHAPE_DECOMP_BUILD_FUZZERS=ON
# (scripts/run_fuzzers.sh does it). The libraries are then built with
# -fsanitize=address,undefined,fuzzer-no-link so the fuzzers see their coverage.
function(shape_decomp_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

shape_decomp_fuzzer(fuzz_off_reader fuzz_off_reader.cpp pcl_mesh_decomp)
shape_decomp_fuzzer(fuzz_label_reader fuzz_label_reader.cpp pcl_decomp_common)
shape_decomp_fuzzer(fuzz_mesh_pipeline fuzz_mesh_pipeline.cpp pcl_mesh_decomp)
