#pragma once
// Event-driven simulation of inelastic rough spheres with Coulomb friction in a periodic cube
// (Herbst, Huthmann & Zippelius 2000, Sec. 3.2). Collisions go through roughcool::CollisionRule, the only
// implementation of the Walton rule. The engine is described in docs/sim.md.
//
// Units inside the engine: diameter a = 1, mass m = 1. "Physical" units are those of the run: velocities in
// units of sqrt(T_tr(0)), the translational temperature measured at the switch from equilibration to the target
// material; before the switch, the Maxwellian start at T_tr = 1. The engine stores *scaled* velocities
// v_sim = S v_phys (S = cumulative rescaling factor, grows as the gas cools) so that the numbers stay O(1) over any
// number of decades of cooling; times in the engine are scaled accordingly (t_phys = S t_sim).
#include <functional>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "roughcool/sim/protocol.hpp"
#include "roughcool/theory/collision.hpp"
#include "roughcool/theory/enskog.hpp"  // Eq. (19), the Enskog factor of nu
#include "roughcool/theory/enum_names.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/material.hpp"

namespace roughcool::sim {

/// Which event queue the engine uses: the O(1) calendar queue (default) or a binary heap (for comparison).
enum class QueueKind { calendar, binary_heap };

/// The two readings of the paper's density, rho = (4 pi/3) a^3 N/V = 0.101 (Sec. 3.2). With `a` the diameter, as
/// the paper defines it (Sec. 2), the packing fraction (pi/6) a^3 N/V is rho/8 = 0.012625; with `a` read as the
/// radius it is rho itself. docs/compare.md gives the evidence for the default of report and paper (diameter).
enum class PaperDensity { diameter, radius };

/// The packing fraction of a reading of the paper's density.
double paper_packing_fraction(PaperDensity reading);

/// What a packing fraction is, for the provenance of a run: one of the paper's readings (named), or "chosen".
std::string describe_packing_fraction(double phi);

}  // namespace roughcool::sim

template <>
struct roughcool::EnumNames<roughcool::sim::PaperDensity> {
  static constexpr std::string_view parameter = "paper_density";
  static constexpr std::array table{EnumName{sim::PaperDensity::diameter, "diameter"},
                                    EnumName{sim::PaperDensity::radius, "radius"}};
};

template <>
struct roughcool::EnumNames<roughcool::sim::QueueKind> {
  static constexpr std::string_view parameter = "queue";
  static constexpr std::array table{EnumName{sim::QueueKind::calendar, "calendar"},
                                    EnumName{sim::QueueKind::binary_heap, "heap"}};
};

namespace roughcool::sim {

/// The model the event-driven simulation solves, as every output records it.
inline constexpr const char* event_driven_model =
    "Walton rough spheres with Coulomb friction, Eqs. (3)-(7); cohesion Eq. (31)";
/// Most collisions per particle of the elastic equilibration before the switch (the paper's protocol needs ~100).
inline constexpr double sim_max_equilibration = 1e6;

/// Everything that defines a run's dynamics. Validated by the Simulation constructor.
struct Params {
  std::size_t N = 3250;                 ///< number of spheres, >= 2 (and a box of side >= 5 diameters)
  double phi = 0.101;                   ///< volume fraction N (pi/6) a^3 / L^3, in [min_phi, lattice limit]
  Material material;                    ///< target material after the switch
  Cohesion cohesion;                    ///< kappa in units of sqrt(T_tr(0))^(6/5) (converted at every rescale)
  double tc = 0.0;                      ///< t_c model duration in units of tau; 0 = off
  double equilibration = 200.0;         ///< collisions per particle as elastic smooth spheres before the switch
  double epoch = 20.0;                  ///< collisions per particle between synchronisation points (rescale, checks)
  double collapse_ratio = 100.0;        ///< collision rate / Enskog rate at which a run is stopped as collapsed
  std::uint64_t seed = 1;               ///< RandomStream seed
  std::uint64_t stream = 0;             ///< RandomStream stream id (replica number)
  QueueKind queue = QueueKind::calendar;
};

/// Throws InvalidParameter for the first parameter out of range (including boxes too small or too dense, and N
/// too large for the machine's memory at sim_bytes_per_sphere).
void validate(const Params& p);

/// Memory a run needs per sphere, at most: the state (about 210 bytes), the buffers of a checkpoint and a
/// snapshot, and the transient arrays of re-sorting.
inline constexpr double sim_bytes_per_sphere = 400;

/// Smallest volume fraction the engine accepts: below it use the DSMC engine (dsmc.hpp), the Boltzmann limit.
inline constexpr double min_phi = 1e-4;

/// Largest volume fraction the simple-cubic lattice start accepts for N spheres.
double max_lattice_phi(std::size_t N);

/// nu = (16/3) sqrt(pi/m) a^2 n g(a) (docs/theory.md, units): tau = nu sqrt(T_tr(0)) t. Units a = m = 1.
double collision_nu(double phi);

/// Result of check_invariants(): empty `problems` means all hold.
struct InvariantReport {
  double min_distance = 0;              ///< smallest centre distance found (diameter 1)
  double momentum = 0;                  ///< |sum v_phys| / sqrt(2 N E_phys(switch)): relative total momentum
  double energy_error = 0;              ///< |E - E_bookkept| / E since the last synchronisation
  std::vector<std::string> problems;
  bool ok() const { return problems.empty(); }
};

/// Thrown when the collision rate diverges (inelastic collapse). An EngineStopped (a SolverFailure: the CLI exits
/// with 1): the run protocol keeps the rows measured before.
class CollapseDetected : public EngineStopped {
 public:
  using EngineStopped::EngineStopped;
};

/// Work counters of the engine.
struct EngineStats {
  std::uint64_t stale_events = 0, crossings = 0, cells_scanned = 0, pair_tests = 0;
  std::uint64_t roots = 0;  ///< pair tests that needed the square root (approaching, touching, could win)
};

namespace detail {
class Engine;
}

/// One system of N spheres. Predicting events is const; applying them mutates (DynamO style).
class Simulation {
 public:
  /// Lattice start with Maxwellian velocities (T_tr = 1 exactly, zero total momentum) and zero spin; the
  /// elastic smooth rule is active until switch_material().
  explicit Simulation(const Params& p);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  const Params& params() const;

  /// Runs (or, for a state saved during it, continues) the equilibration, params().equilibration collisions per
  /// particle as elastic smooth spheres, then switch_material(). `at_sync` is called at each synchronisation point
  /// on the way, where save_state() is valid (to checkpoint it).
  void equilibrate(const std::function<void()>& at_sync = {});
  /// Synchronises, rescales velocities to T_tr = 1 (this defines T_tr(0) and the physical units), resets tau and
  /// the collision count to 0 and activates the target material.
  void switch_material();
  bool switched() const;

  enum class Stop { time, collisions, epoch };
  /// Processes events up to physical time tau (exclusive of later events) or `max_collisions` collisions,
  /// whichever comes first; stops early, right after a synchronisation point, returning Stop::epoch.
  Stop advance(double tau_stop, std::uint64_t max_collisions = std::numeric_limits<std::uint64_t>::max());
  /// Convenience: advance() until tau_stop is reached (through any number of synchronisation points).
  void run_to_tau(double tau_stop);
  /// For the run protocol (RunEngine): advance(tau_stop); false if it stopped at a synchronisation point first.
  bool advance_to(double tau_stop) { return advance(tau_stop) != Stop::epoch; }
  /// Convenience: exactly n more collisions.
  void run_collisions(std::uint64_t n);

  Observables observe() const;
  /// Tau of the last processed event (the state's time).
  double tau() const;
  std::uint64_t collisions() const;       ///< since the switch (since the start before it)
  std::uint64_t tc_elastic_collisions() const;  ///< collisions made elastic by the t_c model
  double scale() const;                   ///< cumulative S: v_sim = S v_phys
  double box_length() const;

  /// Kinetic energy (translational + rotational) in physical units and total momentum in physical units.
  double energy() const;
  Vec3 momentum() const;

  /// Checks: no overlaps (centre distances >= 1 - 1e-9), momentum and energy bookkeeping (see docs/sim.md).
  InvariantReport check_invariants() const;

  /// Velocities and angular velocities, in engine (scaled) units: physical = value / scale().
  void velocities(std::vector<double>& v, std::vector<double>& w) const;
  /// All velocities and angular velocities (engine units, original numbering) with N, scale, temperatures, q,
  /// seed, stream and the collision count; tau and provenance are the run protocol's.
  Snapshot snapshot() const;

  /// Engine state at the last synchronisation point (checkpoints happen only there, so a resumed run makes the
  /// same floating-point operations as an uninterrupted one). Only valid right after advance() returned
  /// Stop::epoch or after switch_material(); throws std::logic_error otherwise.
  void save_state(std::string& out) const;
  /// Rebuilds a simulation from save_state() output (already checksummed by the caller).
  static Simulation load_state(const Params& p, const std::string& in, std::size_t& pos);
  bool at_sync_point() const;
  /// Heap memory held by the engine (for the bytes-per-particle figure).
  std::size_t memory_bytes() const;
  /// Work counters since construction (for benchmarks and docs).
  EngineStats stats() const;

 private:
  explicit Simulation(std::unique_ptr<detail::Engine> e);
  std::unique_ptr<detail::Engine> e_;
};

}  // namespace roughcool::sim

template <>
struct roughcool::EnumNames<roughcool::sim::Simulation::Stop> {
  static constexpr std::string_view parameter = "stop";
  static constexpr std::array table{EnumName{sim::Simulation::Stop::time, "time"},
                                    EnumName{sim::Simulation::Stop::collisions, "collisions"},
                                    EnumName{sim::Simulation::Stop::epoch, "epoch"}};
};
