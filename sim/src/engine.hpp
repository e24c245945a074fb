#pragma once
// The event-driven engine (private to sim/), composed of the particle state (engine_state.hpp), the cell grid
// (cell_grid.hpp), the predictor that only reads (predictor.hpp), the event queue (event_queue.hpp) and the
// collision step (collision_step.hpp); checkpoint I/O is engine_checkpoint.cpp. Literate description: docs/sim.md.
//
// Scheme (Lubachevsky 1991; Rapaport's cell crossings; one event per particle):
//  * every particle i carries its own clock t_i ("lazy" or delayed update: positions are advanced only when i
//    takes part in an event), a collision counter, its cell and ONE queue entry: the earlier of its best
//    predicted collision (partner j, j's counter at prediction time) and its next cell-boundary crossing;
//  * a collision event is stale if the partner's counter changed since the prediction: it is dropped and i is
//    re-predicted; i's own entry is re-predicted whenever i collides, so its own counter needs no check;
//  * after a crossing only the 9 newly adjacent cells are searched when the stored collision is still valid;
//  * every `epoch` collisions per particle all particles are synchronised; there the velocities are rescaled
//    (free cooling), invariants and the collapse criterion are checked, storage is re-sorted along a Morton
//    curve of the cells, cell lists and the queue are rebuilt in storage order, and checkpoints may be taken:
//    everything after a synchronisation point is a function of the state saved there, which is what makes
//    resumed runs bit-identical.
// No virtual call on the event path: every component is a concrete class whose hot functions are inline here.
#include <functional>
#include <cmath>
#include <cstdint>
#include <string>

#include "cell_grid.hpp"
#include "collision_step.hpp"
#include "engine_state.hpp"
#include "event_queue.hpp"
#include "predictor.hpp"
#include "roughcool/sim/simulation.hpp"

namespace roughcool::sim::detail {

/// Side of the periodic box holding N spheres of diameter 1 at volume fraction phi.
double box_length_of(std::size_t N, double phi);

class Engine {
 public:
  explicit Engine(const Params& p);

  // ---------------------------------------------------------------- driving
  Simulation::Stop advance(double tau_stop, std::uint64_t max_coll) {
    std::uint64_t done = 0;
    const double t_stop = (tau_stop / nu_ - tphys0_) / S_;  // fixed until the next synchronisation point
    for (;;) {
      if (done >= max_coll) return Simulation::Stop::collisions;
      const std::int32_t i = queue_.top();
      if (i < 0 || !(queue_.key(i) <= t_stop)) return Simulation::Stop::time;
      at_sync_ = false;
      // Start fetching the records of the events likely to come next while this one is processed.
      for (const std::int32_t k : queue_.likely_next(i))
        if (k >= 0) {
          __builtin_prefetch(&s_.slot[k]);
          __builtin_prefetch(&s_.body[k]);
        }
      Slot& sl = s_.slot[i];
      s_.t_now = queue_.key(i);
      if (sl.coll_t <= sl.cross_t()) {
        const std::int32_t j = sl.partner;
        __builtin_prefetch(&s_.slot[j]);  // needed after the collision; its address is known now
        __builtin_prefetch(&s_.w[i]);
        __builtin_prefetch(&s_.w[j]);
        if (s_.body[j].count != sl.pcount) {  // stale: j collided since the prediction
          ++stats_stale_;
          predict_full(i);
          schedule(i);
          continue;
        }
        collide(i, j);
        ++done;
        Predictor::prefetch_neighbourhood(s_, grid_, j);  // its list heads arrive while i searches
        predict_full(i);
        set_crossings(i);
        predict_full(j);
        set_crossings(j);
        schedule(i);
        schedule(j);
        if (epoch_collisions_ >= epoch_len_) {
          epoch_boundary();
          return Simulation::Stop::epoch;
        }
      } else {
        ++stats_cross_;
        cross(i);
      }
    }
  }
  void equilibrate(const std::function<void()>& at_sync);
  void switch_material();

  // ---------------------------------------------------------------- observation
  const Params& params() const { return p_; }
  bool switched() const { return switched_; }
  bool at_sync_point() const { return at_sync_; }
  double tau_now() const { return nu_ * (tphys0_ + s_.t_now * S_); }
  std::uint64_t collisions() const { return collisions_; }
  std::uint64_t tc_elastic() const { return step_.tc_elastic(); }
  double scale() const { return S_; }
  double box_length() const { return grid_.L; }
  double energy() const { return s_.kinetic_energy(inertia_) / (S_ * S_); }
  Vec3 momentum() const;
  Observables observe() const;
  InvariantReport check_invariants() const;
  /// Velocities and spins in engine units, original numbering.
  void velocities(std::vector<double>& v, std::vector<double>& w) const;
  /// Positions at the current time, folded into [0, L), original numbering.
  void positions(std::vector<double>& r) const;
  std::size_t memory_bytes() const {
    return s_.memory_bytes() + grid_.memory_bytes() + predictor_.memory_bytes() + step_.memory_bytes() +
           queue_.memory_bytes();
  }
  EngineStats stats() const {
    return {stats_stale_, stats_cross_, predictor_.cells_scanned, predictor_.pair_tests, predictor_.roots};
  }

  // ---------------------------------------------------------------- checkpoints (engine_checkpoint.cpp)
  void save_state(std::string& out) const;
  void load_state(const std::string& in, std::size_t& pos);

 private:
  void lattice_start();
  double temperature_tr_sim() const;

  // ---------------------------------------------------------------- applying events (mutating)
  // The searches, out of line (the event loop stays small) with state and grid at fixed offsets of `this`.
  [[gnu::noinline]] void predict_full(std::int32_t i) { set_collision(i, predictor_.full(s_, grid_, i)); }
  // After a crossing; out of line, so that the crossing itself inlines into the event loop.
  [[gnu::noinline]] void predict_slab(std::int32_t i, int d, int dir) {
    set_collision(i, predictor_.slab(s_, grid_, i, d, dir));
  }
  void set_collision(std::int32_t i, Prediction pr) {
    Slot& sl = s_.slot[i];
    sl.coll_t = pr.partner >= 0 ? s_.t_now + pr.dt : inf;
    sl.partner = pr.partner;
    sl.pcount = pr.partner >= 0 ? s_.body[pr.partner].count : 0;
  }
  void set_crossings(std::int32_t i) {
    const auto xt = Predictor::crossings(s_, grid_, i);
    for (int d = 0; d < 3; ++d) s_.slot[i].xt[d] = xt[d];
  }
  void schedule(std::int32_t i) { queue_.update(i, std::min(s_.slot[i].coll_t, s_.slot[i].cross_t())); }

  void collide(std::int32_t i, std::int32_t j) {
    Body& a = s_.body[i];
    Body& b = s_.body[j];
    s_.move_to_now(a);
    s_.move_to_now(b);
    Vec3 n;
    for (int d = 0; d < 3; ++d) n[d] = grid_.min_image(a.r[d] - b.r[d]);
    n.normalize();
    E_book_ += step_.apply(a, b, s_.w[i].data(), s_.w[j].data(), i, j, n, [this] { return tau_now(); });
    s_.slot[i].last = j;
    s_.slot[j].last = i;
    ++a.count;
    ++b.count;
    ++collisions_;
    ++epoch_collisions_;
  }

  void cross(std::int32_t i) {
    Body& b = s_.body[i];
    Slot& sl = s_.slot[i];
    s_.move_to_now(b);
    const int d = sl.cross_dim(), dir = b.v[d] > 0 ? 1 : -1;
    int c = sl.cc[d] + dir;
    if (c == grid_.nc) {
      c = 0;
      b.r[d] -= grid_.L;
    } else if (c < 0) {
      c = grid_.nc - 1;
      b.r[d] += grid_.L;
    }
    sl.cc[d] = static_cast<std::int16_t>(c);
    grid_.remove(s_, i);
    grid_.insert(s_, i, sl.cc);
    if (sl.partner >= 0 && s_.body[sl.partner].count != sl.pcount)
      predict_full(i);
    else
      predict_slab(i, d, dir);
    sl.xt[d] = s_.t_now + grid_.cw / std::abs(b.v[d]);  // the next face in d is one cell width away
    schedule(i);
  }

  // ---------------------------------------------------------------- synchronisation points (engine.cpp)
  void sync_point();
  void synchronise();
  void sort_by_cell();
  void rebuild();
  void epoch_boundary();
  void rescale(double s);
  void check_epoch_energy();

  // The rule and the scalars a collision updates first, next to each other (one or two cache lines), then the
  // components with the per-sphere arrays.
  Params p_;
  CollisionStep step_;
  double nu_ = 1, inertia_ = 0.1;
  std::uint64_t epoch_len_ = 1, epoch_collisions_ = 0, collisions_ = 0;
  double tphys0_ = 0, S_ = 1;
  double E_ref_ = 0, E_book_ = 0, T_tr_epoch_ = 1, last_energy_error_ = 0;
  bool switched_ = false, at_sync_ = true;
  ParticleState s_;
  CellGrid grid_;
  Predictor predictor_;
  EventQueue queue_;
  std::uint64_t stats_stale_ = 0, stats_cross_ = 0;
};

}  // namespace roughcool::sim::detail
