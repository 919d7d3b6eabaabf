#pragma once
// The contact Model: finds the overlapping pairs and adds their normal and friction forces.
// Pair forces are computed in parallel into the pair array, then summed per particle over its pairs in
// ascending order, so the result is bit-identical for any number of threads.
#include "dem/contact_force.hpp"
#include "dem/model.hpp"

namespace vac::dem {

class ContactModel final : public Model {
public:
  explicit ContactModel(ContactLawParameters parameters) : parameters_(parameters) {}
  const char* name() const override { return "contact"; }
  void add_forces(World& world) override;
  const ContactLawParameters& parameters() const { return parameters_; }

private:
  ContactLawParameters parameters_;
};

}  // namespace vac::dem
