// The deck's words for the engine's enumerations (api/option_words.hpp):
// every value has one word, no word names two values, so the Lua reader
// and describe() cannot disagree.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "api/option_words.hpp"

using namespace sphlua;

namespace {
template <class E, std::size_t N>
void check_table(const OptionWord<E> (&words)[N], std::initializer_list<E> values) {
  std::set<std::string> seen;
  for (const auto& w : words) CHECK(seen.insert(w.word).second);
  CHECK(N == values.size());
  for (E v : values) CHECK(std::string(word_of(words, v)) != "?");
}
}  // namespace

TEST_CASE("option words: one word per enumerated value, none twice", "[options]") {
  check_table(kKernelWords, {KernelKind::CubicSpline, KernelKind::WendlandC2});
  check_table(kIntegratorWords, {IntegratorKind::Leapfrog, IntegratorKind::PredictorCorrector});
  check_table(kAvSwitchWords, {AvSwitch::None, AvSwitch::MorrisMonaghan, AvSwitch::Balsara, AvSwitch::Shock});
  check_table(kCorrectionWords, {CorrectionKind::Off, CorrectionKind::ShawReid});
  check_table(kCorrectionFormWords, {CorrectionForm::Paper, CorrectionForm::Shepard, CorrectionForm::Conservative});
  check_table(kCorrectionLimiterWords, {CorrectionLimiter::None, CorrectionLimiter::Shock});
  check_table(kContactWords, {ContactMode::CompressionOnly, ContactMode::Continuum});
  check_table(kPlaneKindWords, {PlaneKind::Wall, PlaneKind::Bonded, PlaneKind::Symmetry});
  check_table(kPlaneSlipWords, {PlaneSlip::Free, PlaneSlip::NoSlip});
  check_table(kSmoothingWords, {Smoothing::Constant, Smoothing::Variable});
  CHECK(std::string(word_of(kKernelWords, KernelKind::WendlandC2)) == "wendland-c2");
}
