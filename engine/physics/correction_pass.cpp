// The Shaw-Reid correction's forms for one dimension, SPHLUA_DIM: this file
// is compiled once per dimension (engine/CMakeLists.txt).
#include "physics/correction_pass.hpp"

#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
std::unique_ptr<Pass<D>> make_correction_pass(CorrectionForm form, Real lambda, bool contact, bool limited,
                                              std::shared_ptr<const MirrorGhosts<D>> mirror) {
  switch (form) {
    case CorrectionForm::Shepard:
      return std::make_unique<ShawReidCorrectionPass<D, CorrectionVariant::Shepard>>(lambda, contact, limited, nullptr);
    case CorrectionForm::Conservative:
      return std::make_unique<ShawReidCorrectionPass<D, CorrectionVariant::Conservative>>(lambda, contact, limited,
                                                                                      std::move(mirror));
    case CorrectionForm::Paper: break;
  }
  return std::make_unique<ShawReidCorrectionPass<D, CorrectionVariant::Paper>>(lambda, contact, limited, nullptr);
}

template std::unique_ptr<Pass<SPHLUA_DIM>> make_correction_pass<SPHLUA_DIM>(CorrectionForm, Real, bool, bool,
                                                                           std::shared_ptr<const MirrorGhosts<SPHLUA_DIM>>);

}  // namespace sphlua
