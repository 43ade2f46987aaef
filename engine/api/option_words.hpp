// The words a deck spells the engine's enumerated options with, in one
// place: the Lua layer reads them (and lists them when a deck misspells
// one), describe() prints them, so a --dry-run shows what to write.
#pragma once
#include <cstddef>

#include "api/scene.hpp"

namespace sphlua {

template <class E>
struct OptionWord {
  const char* word;
  E value;
};

inline constexpr OptionWord<KernelKind> kKernelWords[] = {{"cubic-spline", KernelKind::CubicSpline},
                                                          {"wendland-c2", KernelKind::WendlandC2}};
inline constexpr OptionWord<IntegratorKind> kIntegratorWords[] = {
    {"leapfrog", IntegratorKind::Leapfrog}, {"predictor-corrector", IntegratorKind::PredictorCorrector}};
inline constexpr OptionWord<AvSwitch> kAvSwitchWords[] = {{"none", AvSwitch::None},
                                                          {"morris-monaghan", AvSwitch::MorrisMonaghan},
                                                          {"balsara", AvSwitch::Balsara},
                                                          {"shock", AvSwitch::Shock}};
inline constexpr OptionWord<CorrectionKind> kCorrectionWords[] = {{"off", CorrectionKind::Off},
                                                                  {"shaw-reid", CorrectionKind::ShawReid}};
inline constexpr OptionWord<CorrectionForm> kCorrectionFormWords[] = {{"paper", CorrectionForm::Paper},
                                                                      {"shepard", CorrectionForm::Shepard},
                                                                      {"conservative", CorrectionForm::Conservative}};
inline constexpr OptionWord<CorrectionLimiter> kCorrectionLimiterWords[] = {{"shock", CorrectionLimiter::Shock},
                                                                            {"none", CorrectionLimiter::None}};
inline constexpr OptionWord<ContactMode> kContactWords[] = {{"compression-only", ContactMode::CompressionOnly},
                                                            {"continuum", ContactMode::Continuum}};
inline constexpr OptionWord<PlaneKind> kPlaneKindWords[] = {
    {"wall", PlaneKind::Wall}, {"bonded", PlaneKind::Bonded}, {"symmetry", PlaneKind::Symmetry}};
inline constexpr OptionWord<PlaneSlip> kPlaneSlipWords[] = {{"free-slip", PlaneSlip::Free},
                                                            {"no-slip", PlaneSlip::NoSlip}};
inline constexpr OptionWord<Smoothing> kSmoothingWords[] = {{"constant", Smoothing::Constant},
                                                            {"variable", Smoothing::Variable}};

// The deck's word for `value` ("?" for a value the table lacks, which a
// test rules out for every table above).
template <class E, std::size_t N>
constexpr const char* word_of(const OptionWord<E> (&words)[N], E value) {
  for (const auto& w : words)
    if (w.value == value) return w.word;
  return "?";
}

}  // namespace sphlua
