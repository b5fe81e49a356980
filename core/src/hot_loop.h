#pragma once

// APFM_HOT_LOOP marks the few loops that carry the planner's time. On x86-64 Linux with GCC they
// get a second, AVX2 build that the loader picks on CPUs that have it (target_clones: a glibc
// ifunc), so a portable binary still uses the whole vector unit; elsewhere it is empty. Both
// builds do the same IEEE operations in the same order (core builds with -ffp-contract=off, so no
// multiply and add fuse into an FMA), and results do not depend on the CPU.
#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__)
#define APFM_HOT_LOOP __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define APFM_HOT_LOOP
#endif

namespace apfm {

/// Four doubles the compiler keeps in one AVX register (two SSE registers in the portable build),
/// for the loops GCC does not vectorize by itself. Locals only: passed by value between
/// functions their ABI differs between the builds.
using Double4 = double __attribute__((vector_size(4 * sizeof(double))));
/// The lanes of a comparison of two Double4: all ones where true.
using Mask4 = long long __attribute__((vector_size(4 * sizeof(double))));

}  // namespace apfm
