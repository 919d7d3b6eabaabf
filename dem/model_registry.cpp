#include "dem/model_registry.hpp"

#include "dem/models/bead_chain_model.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/damping_model.hpp"
#include "dem/models/gravity_model.hpp"
#include "dem/models/point_load_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "dem/models/support_model.hpp"
#include "dem/models/wall_model.hpp"

namespace vac::dem {

const std::vector<ModelType>& model_types() {
  static const std::vector<ModelType> types = {
      {"contact", read_contact_model, true},  {"atmospheric_pressure", read_pressure_model},
      {"gravity", read_gravity_model, true},  {"point_loads", read_point_load_model, true},
      {"supports", read_support_model, true}, {"damping", read_damping_model, true},
      {"bead_chain", read_bead_chain_model},  {"walls", read_wall_model, true},
  };
  return types;
}

const ModelType* find_model_type(std::string_view type) {
  for (const ModelType& t : model_types())
    if (t.type == type) return &t;
  return nullptr;
}

}  // namespace vac::dem
