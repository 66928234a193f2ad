/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Internal: used by the SDAU class templates, no stability promise (namespace pcl::sdau::detail).
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The number of threads a step uses for a requested count, as in PCL's OMP classes:
  * 0 means automatic (the number of processors); without OpenMP always 1. */
inline unsigned int
threadCount (unsigned int requested)
{
#ifdef _OPENMP
  return requested == 0 ? static_cast<unsigned int> (omp_get_num_procs ()) : requested;
#else
  (void) requested;
  return 1;
#endif
}

} // namespace detail
} // namespace sdau
} // namespace pcl
