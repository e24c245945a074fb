// Parameters of the event-driven engine and the Simulation facade over detail::Engine (engine.hpp).
#include "roughcool/sim/simulation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "engine.hpp"

namespace roughcool::sim {

double paper_packing_fraction(PaperDensity reading) {
  constexpr double rho = 0.101;  // Sec. 3.2: rho = (4 pi/3) a^3 N/V
  return reading == PaperDensity::diameter ? rho / 8 : rho;
}

std::string describe_packing_fraction(double phi) {
  if (phi == paper_packing_fraction(PaperDensity::diameter))
    return "the paper's rho = 0.101 read with a the diameter (paper density 'diameter', phi = rho/8)";
  if (phi == paper_packing_fraction(PaperDensity::radius))
    return "the paper's rho = 0.101 read with a the radius (paper density 'radius', phi = rho)";
  return "chosen (neither reading of the paper's rho = 0.101)";
}

double max_lattice_phi(std::size_t N) {
  // Simple-cubic lattice of n^3 >= N sites, spacing L/n must exceed the diameter by a small margin (1e-3)
  // so that the start has no contacts: phi = N (pi/6) / L^3 with L = n (1 + 1e-3).
  std::size_t n = 1;
  while (n * n * n < N) ++n;
  const double L = static_cast<double>(n) * (1.0 + 1e-3);
  return static_cast<double>(N) * std::numbers::pi / 6.0 / (L * L * L);
}

namespace detail {
double box_length_of(std::size_t N, double phi) {
  return std::cbrt(static_cast<double>(N) * std::numbers::pi / (6.0 * phi));
}
}  // namespace detail

void validate(const Params& p) {
  if (p.N < 2) throw InvalidParameter("N", "an integer >= 2", static_cast<double>(p.N));
  if (p.N > (std::size_t{1} << 30)) throw InvalidParameter("N", "an integer <= 2^30", static_cast<double>(p.N));
  detail::check_memory("N", p.N, sim_bytes_per_sphere, 1);
  // Below 1e-4 a free flight crosses hundreds of cells and a run takes hours for no new physics: the dilute
  // (Boltzmann) limit is what DSMC (dsmc.hpp) computes.
  const double pmax = max_lattice_phi(p.N);
  if (!(p.phi >= min_phi))
    throw InvalidParameter("phi", fmt::format("[{}, {:.6g}] (N = {}; the dilute limit is DSMC's)", min_phi, pmax, p.N),
                           p.phi);
  if (!(p.phi <= pmax))
    throw InvalidParameter("phi", fmt::format("[{}, {:.6g}] (simple-cubic lattice start with N = {})", min_phi, pmax, p.N),
                           p.phi);
  // Searches take the nearest periodic image. Spheres in neighbouring cells are at most 2 cell widths apart per
  // dimension, less than L/2 only with at least 5 cells per side (with 3 or 4 the nearest image at prediction time
  // can be the wrong one, and collisions are missed). Cells are at least 1 wide, so the box needs side >= 5.
  if (detail::box_length_of(p.N, p.phi) < 5.0)
    throw InvalidParameter(
        "N", fmt::format(">= {} (a box of side >= 5 diameters at phi = {})",
                         static_cast<std::uint64_t>(std::ceil(125.0 * 6.0 * p.phi / std::numbers::pi - 1e-9)), p.phi),
        static_cast<double>(p.N));
  validate(p.material);
  validate(p.cohesion);
  if (!(p.tc >= 0.0 && std::isfinite(p.tc))) throw InvalidParameter("tc", "[0, inf)", p.tc);
  if (!(p.equilibration >= 0.0 && p.equilibration <= sim_max_equilibration))
    throw InvalidParameter("equilibration", fmt::format("[0, {:g}] collisions per particle", sim_max_equilibration),
                           p.equilibration);
  if (!(p.epoch >= 1.0 && std::isfinite(p.epoch)))
    throw InvalidParameter("epoch", "[1, inf) collisions per particle", p.epoch);
  if (!(p.collapse_ratio > 1.0)) throw InvalidParameter("collapse_ratio", "(1, inf]", p.collapse_ratio);
}

double collision_nu(double phi) {
  const double n = phi * 6.0 / std::numbers::pi;  // number density, a = 1
  return 16.0 / 3.0 * std::sqrt(std::numbers::pi) * n * carnahan_starling_g(phi);
}

// ------------------------------------------------------------------ Simulation facade
Simulation::Simulation(const Params& p) : e_(std::make_unique<detail::Engine>(p)) {}
Simulation::Simulation(std::unique_ptr<detail::Engine> e) : e_(std::move(e)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const Params& Simulation::params() const { return e_->params(); }
void Simulation::equilibrate(const std::function<void()>& at_sync) { e_->equilibrate(at_sync); }
void Simulation::switch_material() { e_->switch_material(); }
bool Simulation::switched() const { return e_->switched(); }
Simulation::Stop Simulation::advance(double tau_stop, std::uint64_t max_collisions) {
  return e_->advance(tau_stop, max_collisions);
}
void Simulation::run_to_tau(double tau_stop) {
  while (advance(tau_stop) == Stop::epoch) {
  }
}
void Simulation::run_collisions(std::uint64_t n) {
  const std::uint64_t target = collisions() + n;
  while (collisions() < target)
    if (advance(std::numeric_limits<double>::infinity(), target - collisions()) == Stop::time) break;
}
Observables Simulation::observe() const { return e_->observe(); }
double Simulation::tau() const { return e_->tau_now(); }
std::uint64_t Simulation::collisions() const { return e_->collisions(); }
std::uint64_t Simulation::tc_elastic_collisions() const { return e_->tc_elastic(); }
double Simulation::scale() const { return e_->scale(); }
double Simulation::box_length() const { return e_->box_length(); }
double Simulation::energy() const { return e_->energy(); }
Vec3 Simulation::momentum() const { return e_->momentum(); }
InvariantReport Simulation::check_invariants() const { return e_->check_invariants(); }
void Simulation::velocities(std::vector<double>& v, std::vector<double>& w) const { e_->velocities(v, w); }
Snapshot Simulation::snapshot() const {
  const Observables o = observe();
  Snapshot s;
  s.N = params().N;
  s.scale = scale();
  s.T_tr = o.T_tr;
  s.T_rot = o.T_rot;
  s.q = params().material.q;
  s.seed = params().seed;
  s.stream = params().stream;
  s.collisions = collisions();
  velocities(s.v, s.w);
  e_->positions(s.r);
  s.box_length = box_length();
  s.phi = params().phi;
  return s;
}
void Simulation::save_state(std::string& out) const { e_->save_state(out); }
Simulation Simulation::load_state(const Params& p, const std::string& in, std::size_t& pos) {
  auto e = std::make_unique<detail::Engine>(p);
  e->load_state(in, pos);
  return Simulation(std::move(e));
}
bool Simulation::at_sync_point() const { return e_->at_sync_point(); }
std::size_t Simulation::memory_bytes() const { return e_->memory_bytes(); }
EngineStats Simulation::stats() const { return e_->stats(); }

}  // namespace roughcool::sim
