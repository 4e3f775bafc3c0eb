#include "sph/vector_isa.hpp"

#include <atomic>
#include <stdexcept>
#include <string>

namespace bsph {

namespace {
// -1: not chosen (the CPU's widest); otherwise a VectorIsa.
std::atomic<int> chosen{-1};
}  // namespace

bool cpu_has(VectorIsa isa) {
  switch (isa) {
    case VectorIsa::baseline:
      return true;
    case VectorIsa::avx2:
#if BSPH_ISA_DISPATCH
      return __builtin_cpu_supports("avx2");
#elif defined(__AVX2__)
      return true;  // the whole build requires it
#else
      return false;
#endif
    case VectorIsa::avx512:
#if BSPH_ISA_DISPATCH
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq");
#elif defined(__AVX512F__)
      return true;
#else
      return false;
#endif
  }
  return false;
}

VectorIsa vector_isa() {
  const int c = chosen.load(std::memory_order_relaxed);
  if (c >= 0) return static_cast<VectorIsa>(c);
  static const VectorIsa widest = cpu_has(VectorIsa::avx512) ? VectorIsa::avx512
                                  : cpu_has(VectorIsa::avx2)   ? VectorIsa::avx2
                                                               : VectorIsa::baseline;
  return widest;
}

void choose_vector_isa(std::optional<VectorIsa> isa) {
  if (isa && !cpu_has(*isa))
    throw std::invalid_argument("this CPU does not have " + std::string(vector_isa_name(*isa)));
#if !BSPH_ISA_DISPATCH
  // One copy only: a build for the host CPU (or a non-x86 one) cannot run the baseline copy.
  if (isa && *isa != vector_isa())
    throw std::invalid_argument("this build has one copy of the hot loops, for " +
                                std::string(vector_isa_name(vector_isa())));
#endif
  chosen.store(isa ? static_cast<int>(*isa) : -1, std::memory_order_relaxed);
}

std::string_view vector_isa_name(VectorIsa isa) {
  switch (isa) {
    case VectorIsa::avx2:
      return "avx2";
    case VectorIsa::avx512:
      return "avx512";
    case VectorIsa::baseline:
      break;
  }
  return "baseline";
}

VectorIsa vector_isa_named(std::string_view name) {
  for (const VectorIsa isa : {VectorIsa::baseline, VectorIsa::avx2, VectorIsa::avx512})
    if (name == vector_isa_name(isa)) return isa;
  throw std::invalid_argument("no instruction set named \"" + std::string(name) + "\" (baseline, avx2, avx512)");
}

}  // namespace bsph
