// Energies summed over the bodies.
#include "passid/dynamics/energy.hpp"

namespace passid::dynamics {

double kineticEnergy(const Model& model, const Data& data) {
  double e = 0.0;
  for (int i = 0; i < model.nbodies(); ++i) {
    const Force h = model.inertia[i] * data.v[i];
    e += h.linear.dot(data.v[i].linear) + h.angular.dot(data.v[i].angular);
  }
  return 0.5 * e;
}

double potentialEnergy(const Model& model, const Data& data) {
  double e = 0.0;
  for (int i = 0; i < model.nbodies(); ++i) {
    const Inertia& I = model.inertia[i];
    e -= I.mass * model.gravity.dot(data.oMi[i].act(I.com()));
  }
  return e;
}

}  // namespace passid::dynamics
