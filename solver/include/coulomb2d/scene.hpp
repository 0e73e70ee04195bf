#pragma once
// A scene: the oscillator (Eqs. 10-12), its forcing, its start state and how to run it.
// Scenes are plain data; scene_file.hpp reads them from TOML.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "coulomb2d/forcing.hpp"
#include "coulomb2d/state.hpp"

namespace coulomb2d {

/// The dimensionless system of Eqs. (10)-(12): m = N = k = 1, xi = c / sqrt(k m) per axis
/// (xi is twice the damping ratio zeta), kinetic and static friction coefficients.
/// As in a scene file, mu_s defaults to mu_k: `System{.xi_x = 1, .xi_y = 1, .mu_k = 0.4}` has
/// mu_s = 0.4 (the default member initializer reads mu_k, declared before it). Write it with
/// designated initializers; assigning mu_k alone later leaves mu_s as it was.
struct System {
  double xi_x = 0.0;
  double xi_y = 0.0;
  double mu_k = 0.0;
  double mu_s = mu_k;
  bool isotropic_damping() const { return xi_x == xi_y; }
};

/// The friction law.
enum class Model {
  xia,           ///< Xia's regularised law, Eqs. (14)-(27), sech weight per velocity component
  xia_isotropic, ///< the same with the weight sech(alpha |v|): rotation invariant
  exact,         ///< set-valued isotropic Coulomb friction (docs/physics.md)
};

/// How the equations are solved. `automatic` picks dopri5 for the Xia models and the event-driven
/// solver (or its 1-D analytic reduction) for the exact model.
enum class Method { automatic, dopri5, rk4, rosenbrock4, event, moreau };

/// Two readings of the stick-phase resultant, Eqs. (21)-(22) with (17) (docs/physics.md).
enum class StickResultant {
  consistent, ///< F_l = F_in - clamp(F_in, mu_s): zero while |F_in| < mu_s (default)
  literal,    ///< F_l = F_in - mu_s e_theta as printed: a spurious push mu_s - |F_in| at rest
};

struct RunSettings {
  /// The exact law unless the scene names another: Xia's model at alpha 1e3 is a few percent
  /// off on ordinary damper scenes (docs/scene-files.md, "[run]").
  Model model = Model::exact;
  Method method = Method::automatic;
  double alpha = 1000.0; ///< Xia's sech parameter, Eqs. (25)-(26)
  StickResultant stick_resultant = StickResultant::consistent;
  double periods = 40.0;          ///< run length in statistics periods
  std::optional<double> period;   ///< statistics period; default: the common forcing period
  std::optional<double> duration; ///< run length in time units; overrides periods
  std::optional<double> rtol;     ///< default: 1e-8 (xia), 1e-12 (exact, event)
  std::optional<double> atol;     ///< default: rtol / 100
  double dt = 1e-3;               ///< fixed step of rk4 and moreau
  double theta = 0.5;             ///< Moreau-Jean theta
  /// Smooth models have no v == 0: "at rest" means speed below stick_speed times the largest
  /// speed of the analysis window, for at least stick_min_duration times the period.
  double stick_speed = 1e-3;
  double stick_min_duration = 1e-3;
  long long max_steps = 20'000'000; ///< step budget; exceeding it ends the run with a status
};

struct Scene {
  std::string title;
  std::filesystem::path source; ///< the file it was read from; empty when built in code
  System system;
  Forcing forcing;
  State start{}; ///< default: rest at the origin
  RunSettings run;
};

std::string_view to_string(Model);
std::string_view to_string(Method);
std::string_view to_string(StickResultant);
std::optional<Model> parse_model(std::string_view);
std::optional<Method> parse_method(std::string_view);
std::optional<StickResultant> parse_stick_resultant(std::string_view);

/// The method that actually runs: resolves Method::automatic for the scene's model.
Method effective_method(const RunSettings&);
double effective_rtol(const RunSettings&);
double effective_atol(const RunSettings&);

/// The statistics period: run.period, else the common forcing period, else (no forcing) the
/// natural period 2 pi. nullopt when the forcing frequencies have no common period; then the
/// scene must give run.duration.
std::optional<double> statistics_period(const Scene&);
/// The run length: run.duration, else run.periods times the statistics period.
double run_duration(const Scene&);

/// An invalid scene: the message names the file, the key and what is allowed.
/// what() reads `FILE[:LINE:COLUMN]: KEY ...: ...`, e.g.
/// `scene.toml:12:9: run.alpha = -5: must be a finite number > 0 and <= 1e12`
/// (`<scene>` for a scene built in code). key() is the full dotted TOML key (`forcing.x.beta`,
/// `forcing.y.harmonics[1].Omega`), or `(syntax)` for malformed TOML and `(file)` for a file that
/// cannot be read. Thrown by the scene reader (scene_file.hpp), validate_scene() and solve().
class SceneError : public std::runtime_error {
public:
  SceneError(std::string file, std::string key, const std::string& message,
             std::string allowed = {})
      : std::runtime_error(message), file_(std::move(file)), key_(std::move(key)),
        allowed_(std::move(allowed)) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  /// What the key allows, e.g. "a finite number > 0 and <= 1e12" (empty when not applicable).
  const std::string& allowed() const { return allowed_; }

private:
  std::string file_;
  std::string key_;
  std::string allowed_;
};

/// Checks a scene by the rules of scene files (docs/scene-files.md, "Bad input"); messages name
/// the TOML keys. Throws SceneError. solve() calls it first.
void validate_scene(const Scene&);

} // namespace coulomb2d
