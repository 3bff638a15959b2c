#include <cmath>
#include "spec/spec.hpp"

namespace trajgen {

double Vehicle::induced_drag_factor() const {
  const double pi = 3.141592653589793;
  return 1.0 / (pi * aspect_ratio() * oswald_efficiency);
}

}  // namespace trajgen
