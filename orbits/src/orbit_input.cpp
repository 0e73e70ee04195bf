// The input of the orbit command and of Python's coulomb2d.orbit (orbit_input.hpp).
#include "coulomb2d/orbits/orbit_input.hpp"

#include <charconv>
#include <utility>

namespace coulomb2d::orbits {

namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

} // namespace

OrbitInput orbit_input(const std::function<Scene(const SceneOverrides&)>& read,
                       const OrbitArguments& a) {
  const auto flag = [&](const std::string& name) { return a.prefix + name; };
  const auto typed = [&](const std::string& name, const std::string& printed) {
    const auto it = a.typed.find(name);
    return it != a.typed.end() && !it->second.empty() ? it->second : printed;
  };
  SceneOverrides o;
  if (a.model) o.push_back({"run.model", *a.model, flag("model"), *a.model});
  if (a.method) o.push_back({"run.method", *a.method, flag("method"), *a.method});
  if (a.alpha) o.push_back({"run.alpha", *a.alpha, flag("alpha"), typed("alpha", "")});
  if (a.rtol) o.push_back({"run.rtol", *a.rtol, flag("rtol"), typed("rtol", "")});

  OrbitInput in{read(o), {}};
  const Scene& s = in.scene;
  const std::string label = s.source.empty() ? std::string("<scene>") : s.source.string();
  const auto fail = [&](const std::string& key, const std::string& what,
                        const std::string& allowed) {
    throw SceneError(s.source.string(), key, label + ": " + what, allowed);
  };
  if (a.model && *a.model == "moreau")
    fail("run.model",
         flag("model") +
             " = moreau (run.model): the orbit's period map runs the exact law "
             "itself; must be one of \"xia\", \"xia-isotropic\", \"exact\" (" +
             flag("method") + " moreau sets the marching run that starts Newton)",
         "one of \"xia\", \"xia-isotropic\", \"exact\"");
  if (a.rtol && !(*a.rtol <= 1e-3))
    fail("run.rtol",
         flag("rtol") + " = " + typed("rtol", shortest(*a.rtol)) +
             " (run.rtol): must be a finite number > 0 and <= 1e-3 for an orbit (Newton's "
             "residual tolerance is rtol (1 + |s|))",
         "a finite number > 0 and <= 1e-3");
  if (a.multiple < 1 || a.multiple > 1000)
    fail("multiple",
         flag("multiple") + " = " + std::to_string(a.multiple) +
             ": must be an integer 1 ... 1000 (the orbit's period in statistics periods)",
         "an integer 1 ... 1000");
  for (const auto& [axis, f] : {std::pair{"x", &s.forcing.x}, {"y", &s.forcing.y}})
    if (!f->harmonic_only())
      fail(std::string("forcing.") + axis + ".series",
           std::string("forcing.") + axis +
               ".series: orbit needs harmonic forcing (a sum of harmonics with a common period)",
           "harmonic forcing");
  if (!statistics_period(s))
    fail("run.period",
         "run.period: the forcing frequencies have no common period; orbit needs one (give "
         "run.period if the forcing has one)",
         "a common period of the forcing");
  in.options.multiple = static_cast<int>(a.multiple);
  in.options.rtol = a.rtol;
  if (!a.transverse) in.options.transverse_sizes.clear();
  return in;
}

} // namespace coulomb2d::orbits
