#include "common/ribbon_fragments.hpp"

#include <cstdio>

#include "engine/body_state.hpp"
#include "engine/bonded_ribbon.hpp"
#include "pipeline/fragment_shape.hpp"

namespace rm {

std::vector<RibbonFragment> ribbonFragments(const BondedRibbon& ribbon, int ribbonId, bool shapes) {
  int count = 0;
  const std::vector<int> label = fragmentLabels(ribbon.bonds(), ribbon.sphereCount(), &count);
  std::vector<RibbonFragment> out(count);
  const double m = ribbon.spec().sphereMass();
  for (int f = 0; f < count; ++f) {
    out[f].ribbon = ribbonId;
    out[f].fragment = f;
  }
  for (int i = 0; i < ribbon.sphereCount(); ++i) {
    RibbonFragment& f = out[label[i]];
    const BodyState s = bodyState(ribbon.sphere(i));
    f.sphere_ids.push_back(i);
    ++f.spheres;
    f.centre += s.pose.translation();
    f.velocity += s.velocity;
  }
  std::vector<Eigen::Vector3d> centres;
  for (RibbonFragment& f : out) {
    f.mass = f.spheres * m;
    f.centre /= f.spheres;
    f.velocity /= f.spheres;
    if (!shapes) continue;
    centres.clear();
    for (int i : f.sphere_ids) centres.push_back(ribbon.position(i));
    const FragmentShape shape = fragmentShape(centres, ribbon.spec().sphere_radius);
    f.sieve_size = shape.sieve_size;
    f.longest = shape.longest;
  }
  return out;
}

std::vector<Fragment> sieveFragments(const std::vector<RibbonFragment>& fragments) {
  std::vector<Fragment> out;
  out.reserve(fragments.size());
  for (const RibbonFragment& f : fragments) out.push_back({f.mass, f.sieve_size, f.longest});
  return out;
}

std::string ribbonFragmentsCsv(const std::vector<RibbonFragment>& fragments) {
  std::string s = "ribbon,fragment,spheres,mass_kg,sieve_size_m,longest_m,x_m,y_m,z_m\n";
  char line[256];
  for (const RibbonFragment& f : fragments) {
    std::snprintf(line, sizeof line, "%d,%d,%d,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g\n", f.ribbon,
                  f.fragment, f.spheres, f.mass, f.sieve_size, f.longest, f.centre.x(),
                  f.centre.y(), f.centre.z());
    s += line;
  }
  return s;
}

}  // namespace rm
