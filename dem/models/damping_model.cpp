#include "dem/models/damping_model.hpp"

namespace vac::dem {

std::unique_ptr<Model> DampingModelSpec::create(const SceneSpec&) const { return std::make_unique<DampingModel>(kind, coefficient); }

std::shared_ptr<const ModelSpec> read_damping_model(const io::TomlTable& t, const SceneSpec&) {
  t.only_keys({"type", "kind", "coefficient"});
  auto spec = std::make_shared<DampingModelSpec>();
  spec->kind = t.choice("kind", "cundall", {"cundall", "viscous"}) == "cundall" ? DampingKind::cundall : DampingKind::viscous;
  spec->coefficient = t.positive("coefficient", spec->kind == DampingKind::cundall ? 0.7 : 1.0);
  if (spec->kind == DampingKind::cundall && spec->coefficient >= 1)
    t.fail("coefficient", "Cundall's alpha = " + format_number(spec->coefficient) + " must lie in (0, 1)");
  return spec;
}

}  // namespace vac::dem
