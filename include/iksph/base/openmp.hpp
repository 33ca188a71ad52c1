// OpenMP pragma macros that expand to nothing when OpenMP is disabled.
#pragma once

/// Emits `#pragma omp <args>` when compiled with OpenMP, nothing otherwise
/// (so -Wall -Werror builds without -fopenmp see no unknown pragmas).
#if defined(_OPENMP)
#define IKSPH_DETAIL_PRAGMA(...) _Pragma(#__VA_ARGS__)
#define IKSPH_OMP(...) IKSPH_DETAIL_PRAGMA(omp __VA_ARGS__)
#else
#define IKSPH_OMP(...)
#endif

/// `#pragma omp parallel for schedule(static)`. Meant for gather loops where
/// iteration i writes only its own outputs, so results are thread-count independent.
#define IKSPH_OMP_PARALLEL_FOR IKSPH_OMP(parallel for schedule(static))
