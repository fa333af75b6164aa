#include "ntrailer/reference.hpp"

namespace ntrailer {

ReferenceSample<Jet> Reference::sample_jet(double t, int order) const {
  const ReferenceJets j = jets(t, order + 2);
  ReferenceSample<Jet> s;
  s.q = {j.theta.truncated(order), j.x.truncated(order), j.y.truncated(order)};
  const Jet dth = j.theta.differentiated(), dx = j.x.differentiated(), dy = j.y.differentiated();
  s.dq = {dth.truncated(order), dx.truncated(order), dy.truncated(order)};
  s.ddq = {dth.differentiated().truncated(order), dx.differentiated().truncated(order),
           dy.differentiated().truncated(order)};
  s.v = j.v.truncated(order);
  s.omega = j.omega.truncated(order);
  return s;
}

}  // namespace ntrailer
