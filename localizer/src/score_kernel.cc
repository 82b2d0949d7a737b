// The two instantiations of the score kernel (score_kernel.h) and the choice between them. This
// file is compiled with -ffp-contract=off (localizer/CMakeLists.txt): no a·b + c is fused, so both
// give the bits of the scalar formulas.
#include "score_kernel.h"

namespace steadymap::internal {

void score_lanes_sse2(const KernelConstants& k, const PairLanes& pairs, std::size_t n, double* term, double* best_l) {
  score_lanes<2>(k, pairs, n, term, best_l);
}

void locate_lanes_sse2(const LocateConstants& k, const double* x, const double* y, const double* c, const double* s,
                       std::size_t n, CellPlaces* out) {
  locate_lanes<2>(k, x, y, c, s, n, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void locate_lanes_avx2(const LocateConstants& k, const double* x, const double* y,
                                                       const double* c, const double* s, std::size_t n, CellPlaces* out) {
  locate_lanes<4>(k, x, y, c, s, n, out);
}

LocateLanesFn locate_lanes_for_this_cpu() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? locate_lanes_avx2 : locate_lanes_sse2;
}

__attribute__((target("avx2"))) void score_lanes_avx2(const KernelConstants& k, const PairLanes& pairs, std::size_t n,
                                                      double* term, double* best_l) {
  score_lanes<4>(k, pairs, n, term, best_l);
}

ScoreLanesFn score_lanes_for_this_cpu() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? score_lanes_avx2 : score_lanes_sse2;
}
#else
void locate_lanes_avx2(const LocateConstants& k, const double* x, const double* y, const double* c, const double* s,
                       std::size_t n, CellPlaces* out) {
  locate_lanes<2>(k, x, y, c, s, n, out);
}

LocateLanesFn locate_lanes_for_this_cpu() { return locate_lanes_sse2; }

void score_lanes_avx2(const KernelConstants& k, const PairLanes& pairs, std::size_t n, double* term, double* best_l) {
  score_lanes<2>(k, pairs, n, term, best_l);
}

ScoreLanesFn score_lanes_for_this_cpu() { return score_lanes_sse2; }
#endif

}  // namespace steadymap::internal
