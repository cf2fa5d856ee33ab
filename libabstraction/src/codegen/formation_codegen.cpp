// The on-board formation controller as C99 (formation_codegen.h): detector.cpp, the label
// choice of ControlPolicy::decision and actuator.cpp, each formula in the library's order
// of floating-point operations, so the two agree to the bit. O(regions x labels + loop).

#include "abstraction/codegen/formation_codegen.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>

#include "abstraction/control/controller.h"
#include "des/codegen/codegen_names.h"
#include "des/support/constants.h"
#include "des/support/error.h"

namespace abstraction {

namespace {

constexpr const char* kLoopPrefix = "formation_loop";
using des::kPi;

// %.17g round-trips every double, and a '.' keeps an integral value a double literal.
std::string c_double(double value) {
  if (!std::isfinite(value))
    throw des::ModelError("des codegen --formation: a table holds a value that is not finite");
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  std::string out = text;
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

// "FORMATION_LABEL_CTHETA_PLUS" for "Ctheta+".
std::string label_constant(Label label) {
  std::string out = "FORMATION_LABEL_";
  for (char c : label_name(label))
    out += c == '+'   ? std::string("_PLUS")
           : c == '-' ? std::string("_MINUS")
                      : std::string(1, c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c);
  return out;
}

// The distinct vertex tables and, per region and label, which one applies: the paper's
// tables depend on the sector only, so storing each once keeps formation.c small.
struct TablePool {
  std::vector<VertexTable> tables;
  std::vector<std::uint32_t> index;  // region * kNumLabels + label
};

TablePool pool_tables(const FormationModel& model) {
  TablePool pool;
  std::map<std::array<std::uint64_t, 8>, std::uint32_t> seen;
  for (RegionId id = 0; id < model.partition().num_regions(); ++id)
    for (Label label : kLabels) {
      const VertexTable& table = model.scenario().tables.table(id, label);
      std::array<std::uint64_t, 8> bits{};
      for (std::size_t m = 0; m < 4; ++m) {
        std::memcpy(&bits[2 * m], &table[m].x(), sizeof(double));
        std::memcpy(&bits[2 * m + 1], &table[m].y(), sizeof(double));
      }
      const auto [at, fresh] = seen.emplace(bits, static_cast<std::uint32_t>(pool.tables.size()));
      if (fresh) pool.tables.push_back(table);
      pool.index.push_back(at->second);
    }
  return pool;
}

// The rows of a double table, one {...} per vertex table.
std::string vertex_rows(const TablePool& pool,
                        const std::function<std::string(const Vec2&)>& cell) {
  std::string out;
  for (std::size_t k = 0; k < pool.tables.size(); ++k) {
    out += "  {";
    for (std::size_t m = 0; m < 4; ++m) out += (m ? ", " : "") + cell(pool.tables[k][m]);
    out += k + 1 == pool.tables.size() ? "}\n" : "},\n";
  }
  return out;
}

std::string banner(const FormationModel& model, const des::Automaton& supervisor) {
  return "/* " + std::string(des::kGeneratedMarker) + " --formation from scenario " +
         des::quoted_for_comment(model.scenario().name) + " (" +
         std::to_string(model.partition().num_regions()) + " regions) and supervisor " +
         des::quoted_for_comment(supervisor.name()) + " (" +
         std::to_string(supervisor.num_states()) + " states). Regenerate rather than edit. */\n";
}

std::string header(const FormationModel& model, const des::Automaton& supervisor) {
  const PolarPartition& partition = model.partition();
  std::string out = banner(model, supervisor);
  out += R"(#ifndef FORMATION_H
#define FORMATION_H

#include <stdbool.h>
#include <stdint.h>

#include "formation_loop.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The polar partition: region id = ring * FORMATION_NUM_SECTORS + sector, 0-based (the
   paper's R_i_j is ring i - 1, sector j - 1); FORMATION_OUTSIDE is beyond the horizon. */
)";
  out += "#define FORMATION_NUM_RINGS " + std::to_string(partition.num_rings()) + "\n";
  out += "#define FORMATION_NUM_SECTORS " + std::to_string(partition.num_sectors()) + "\n";
  out += "#define FORMATION_NUM_REGIONS " + std::to_string(partition.num_regions()) + "u\n";
  out += "#define FORMATION_OUTSIDE FORMATION_NUM_REGIONS\n\n";
  out += "/* The control labels. */\ntypedef enum {\n";
  for (Label label : kLabels)
    out += "  " + label_constant(label) + " = " + std::to_string(static_cast<int>(label)) +
           ", /* " + des::quoted_for_comment(std::string(label_name(label))) + " */\n";
  out += "  FORMATION_NO_LABEL_YET = " + std::to_string(kNumLabels) +
         " /* before the first step */\n} formation_label;\n";
  out += "#define FORMATION_NUM_LABELS " + std::to_string(kNumLabels) + "u\n\n";
  out +=
      R"(/* What formation_step returns: running, or why the controller stopped (then for good). */
typedef enum {
  FORMATION_RUNNING = 0,
  FORMATION_NO_RANK_AT_START = 1, /* the supervisor cannot force the formation at all */
  FORMATION_EVENT_REJECTED = 2,   /* a region entered that the abstraction rules out */
  FORMATION_NO_LABEL = 3          /* no label to apply: beyond the horizon, or a dead end */
} formation_status;

/* One vertex value turning from its old to its new value (Theorem 3). */
typedef struct {
  bool active;
  double from_radius, to_radius, from_angle, sweep;
  double start[2]; /* the value at fraction 0, which the switching call itself needs */
} formation_rotation;

/* Set by formation_init, changed only by formation_step; read region, label and status. */
typedef struct {
  formation_loop_state loop; /* the closed loop plant || supervisor */
  formation_status status;
  bool started;
  uint32_t region;       /* where the actuator applies its label */
  formation_label label; /* the label applied */
  uint32_t table;        /* the label's vertex table in the region */
  formation_rotation rotation[4];
  double rotation_start, rotation_end; /* no vertex rotates at or after rotation_end */
} formation_state;

/* Before the first step. */
void formation_init(formation_state* state);

/* The controller at time t (s) with the follower's relative position (x, y) (m): on the
   first call, or when (x, y) lies in another region than the last, the detector's events
   go to the supervisor and the label of least rank is applied, rotating the shared
   vertices' values over the transition time; then (*ux, *uy) = u_c(x, y, t) (m/s).
   Times must not decrease. Once stopped it returns the reason and (0, 0). */
formation_status formation_step(formation_state* state, double t, double x, double y,
                                double* ux, double* uy);

/* Whether a vertex value still rotates at t. */
bool formation_rotating(const formation_state* state, double t);

#ifdef __cplusplus
}
#endif

#endif
)";
  return out;
}

std::string source(const FormationModel& model, const des::Automaton& supervisor,
                   const ControlPolicy& policy) {
  const PolarPartition& partition = model.partition();
  const des::Automaton& loop = policy.closed_loop();
  const des::EventId no_event = static_cast<des::EventId>(loop.alphabet().size());
  const FormationEvents& events = model.events();
  const auto loop_event = [&](des::EventId plant_event) {
    const des::EventId e = policy.loop_event(plant_event);
    return e == des::Alphabet::kNoEvent ? no_event : e;
  };
  const TablePool pool = pool_tables(model);

  std::vector<des::EventId> detection;
  std::vector<unsigned> obstacle;
  for (RegionId id = 0; id < partition.num_regions(); ++id) {
    detection.push_back(loop_event(events.detection(id)));
    obstacle.push_back(model.obstacle(id) ? 1 : 0);
  }
  std::vector<unsigned> decision;  // the label, or kNumLabels
  for (des::StateId s = 0; s < loop.num_states(); ++s) {
    const des::Transition* t = policy.decision(s);
    decision.push_back(t ? static_cast<unsigned>(*policy.label(t->event)) : kNumLabels);
  }
  decision.push_back(kNumLabels);  // the no-state decides nothing
  std::vector<des::EventId> label_event;
  for (Label label : kLabels) label_event.push_back(loop_event(FormationEvents::label(label)));
  const bool start_ranked = loop.initial_state() != des::kNoState &&
                            policy.ranks()[loop.initial_state()] != ControlPolicy::kNoRank;

  std::string out = banner(model, supervisor);
  out += "#include <math.h>\n\n#include \"formation.h\"\n\n";
  out += "/* The partition's horizon, ring and sector widths, as the library computed them. */\n";
  out += "static const double formation_horizon = " + c_double(partition.horizon()) + ";\n";
  out += "static const double formation_ring_width = " + c_double(partition.ring_width()) + ";\n";
  out +=
      "static const double formation_sector_width = " + c_double(partition.sector_width()) + ";\n";
  out += "static const double formation_pi = " + c_double(kPi) + ";\n";
  out += "static const double formation_two_pi = " + c_double(2 * kPi) + ";\n";
  out += "/* Quotients this close below an integer are that integer (boundary ownership). */\n";
  out += "static const double formation_snap = " + c_double(kBoundarySnap) + ";\n";
  out += "/* Theorem 3's Delta t (s). */\n";
  out += "static const double formation_transition_time = " +
         c_double(model.scenario().transition_time) + ";\n\n";

  out +=
      "/* The distinct vertex tables: u(v_0..v_3) (m/s), and their norms and angles, which a\n"
      "   switch would otherwise compute with sqrt and atan2, by the library's own calls. */\n";
  const std::string tables = std::to_string(pool.tables.size());
  out += "static const double formation_u[" + tables + "][4][2] = {\n";
  out += vertex_rows(
      pool, [](const Vec2& v) { return "{" + c_double(v.x()) + ", " + c_double(v.y()) + "}"; });
  out += "};\nstatic const double formation_u_radius[" + tables + "][4] = {\n";
  out += vertex_rows(pool, [](const Vec2& v) { return c_double(v.norm()); });
  out += "};\nstatic const double formation_u_angle[" + tables + "][4] = {\n";
  out += vertex_rows(pool, [](const Vec2& v) { return c_double(std::atan2(v.y(), v.x())); });
  out += "};\n/* Each value as a rotation from it starts: |u| (cos, sin)(atan2 u). */\n";
  out += "static const double formation_u_start[" + tables + "][4][2] = {\n";
  out += vertex_rows(pool, [](const Vec2& v) {
    const Vec2 start =
        v.norm() * Vec2(std::cos(std::atan2(v.y(), v.x())), std::sin(std::atan2(v.y(), v.x())));
    return "{" + c_double(start.x()) + ", " + c_double(start.y()) + "}";
  });
  out += "};\n/* The table of each region (row) and label (column). */\n";
  out += "static const " + std::string(des::c_unsigned_type(pool.tables.size())) +
         " formation_table_of[" + std::to_string(pool.index.size()) + "] = {\n";
  des::append_c_values(out, pool.index);
  out +=
      "};\n\n/* The detector: the closed loop's event of entering each region, and whether the\n"
      "   leader alarm Ob follows it; formation_loop_NUM_EVENTS where the supervisor removed\n"
      "   the event. */\n";
  out += "static const " + std::string(des::c_unsigned_type(no_event)) + " formation_detection[" +
         std::to_string(detection.size()) + "] = {\n";
  des::append_c_values(out, detection);
  out +=
      "};\nstatic const uint8_t formation_obstacle[" + std::to_string(obstacle.size()) + "] = {\n";
  des::append_c_values(out, obstacle);
  out += "};\nstatic const uint32_t formation_outside_event = " +
         std::to_string(loop_event(events.outside())) + "u;\n";
  out += "static const uint32_t formation_obstacle_event = " +
         std::to_string(loop_event(events.obstacle())) + "u;\n\n";
  out +=
      "/* The controller: the label of least attractor rank in each closed-loop state (ties\n"
      "   to C0, Cr-, Ctheta+, Ctheta-, Cr+), FORMATION_NO_LABEL_YET where the state waits\n"
      "   or has none; the last entry is the no-state's. */\n";
  out += "static const uint8_t formation_decision[" + std::to_string(decision.size()) + "] = {\n";
  des::append_c_values(out, decision);
  out += "};\n/* The closed loop's event of each label. */\n";
  out += "static const uint32_t formation_label_event[" + std::to_string(kNumLabels) + "] = {\n";
  des::append_c_values(out, label_event);
  out += "};\n/* Whether the closed loop's initial state has a rank. */\n";
  out += std::string("static const bool formation_start_ranked = ") +
         (start_ranked ? "true" : "false") + ";\n\n";

  out += R"(/* to_polar: the origin is (0, 0); theta in [0, 2pi). */
static void formation_polar(double x, double y, double* r, double* theta) {
  double angle;
  if (x == 0 && y == 0) {
    *r = 0;
    *theta = 0;
    return;
  }
  angle = atan2(y, x);
  if (angle < 0) angle += formation_two_pi;
  if (angle >= formation_two_pi) angle = 0;
  *theta = angle;
  *r = sqrt(x * x + y * y);
}

/* PolarPartition's cell of r / dr or theta / dtheta: a quotient just below an integer
   (a point built on a boundary) is that integer. */
static int formation_cell(double quotient) {
  double whole = floor(quotient);
  if (whole + 1 - quotient <= formation_snap * (1 + quotient)) whole += 1;
  return (int)whole;
}

/* PolarPartition::locate_polar. */
static uint32_t formation_locate(double r, double theta) {
  int ring, sector;
  if (!(r <= formation_horizon)) return FORMATION_OUTSIDE;
  ring = formation_cell(r / formation_ring_width);
  if (ring >= FORMATION_NUM_RINGS) ring = FORMATION_NUM_RINGS - 1;
  sector = formation_cell(theta / formation_sector_width);
  if (sector >= FORMATION_NUM_SECTORS) sector = 0;
  return (uint32_t)(ring * FORMATION_NUM_SECTORS + sector);
}

/* std::clamp(value, 0, 1): NaN passes through, as there. */
static double formation_clamp01(double value) {
  return value < 0.0 ? 0.0 : 1.0 < value ? 1.0 : value;
}

/* Actuator::radius_at, angle_at. */
static double formation_radius_at(const formation_rotation* rotation, double fraction) {
  return rotation->from_radius + fraction * (rotation->to_radius - rotation->from_radius);
}

static double formation_angle_at(const formation_rotation* rotation, double fraction) {
  return rotation->from_angle + fraction * rotation->sweep;
}

/* Actuator::rotated: the value at `fraction` of Delta t. At 0 the library's formula
   gives from_radius (cos from_angle, sin from_angle), kept in `start`. */
static void formation_rotated(const formation_rotation* rotation, double fraction, double* u) {
  double radius, angle;
  if (fraction == 0) {
    u[0] = rotation->start[0];
    u[1] = rotation->start[1];
    return;
  }
  radius = formation_radius_at(rotation, fraction);
  angle = formation_angle_at(rotation, fraction);
  u[0] = radius * cos(angle);
  u[1] = radius * sin(angle);
}

/* std::remainder(x, 2pi). For |x| <= 2pi, as for the difference of two atan2 angles,
   the nearest multiple n of 2pi is -1, 0 or 1 (0 at |x| = pi, the tie going to the even
   n), and x -+ 2pi is exact there (Sterbenz), as remainder's result is. */
static double formation_turn(double x) {
  if (!(x >= -formation_two_pi && x <= formation_two_pi)) return remainder(x, formation_two_pi);
  if (x > formation_pi) return x - formation_two_pi;
  if (x < -formation_pi) return x + formation_two_pi;
  return x;
}

/* The fraction of Delta t a rotation has run at t, as Actuator::vertex_values takes it
   (only while rotating). */
static double formation_fraction(const formation_state* state, double t) {
  const double elapsed = (t - state->rotation_start) / formation_transition_time;
  return 0.0 < elapsed ? elapsed : 0.0;
}

/* Actuator::vertex_values at t. */
static void formation_vertex_values(const formation_state* state, double t, double u[4][2]) {
  int m;
  const bool rotating = t < state->rotation_end;
  const double fraction = rotating ? formation_fraction(state, t) : 0;
  for (m = 0; m < 4; ++m) {
    if (rotating && state->rotation[m].active) {
      formation_rotated(&state->rotation[m], fraction, u[m]);
    } else {
      u[m][0] = formation_u[state->table][m][0];
      u[m][1] = formation_u[state->table][m][1];
    }
  }
}

/* Actuator::start. */
static void formation_start(formation_state* state, uint32_t region, int label, double t) {
  int m;
  state->region = region;
  state->label = (formation_label)label;
  state->table = formation_table_of[region * FORMATION_NUM_LABELS + (uint32_t)label];
  for (m = 0; m < 4; ++m) state->rotation[m].active = false;
  state->rotation_start = state->rotation_end = t;
}

/* The ring and sector boundary of vertex m, sectors modulo the circle. */
static void formation_corner(uint32_t region, int m, int* ring, int* sector) {
  *ring = (int)(region / FORMATION_NUM_SECTORS) + (m & 1);
  *sector = ((int)(region % FORMATION_NUM_SECTORS) + (m >> 1)) % FORMATION_NUM_SECTORS;
}

/* Actuator::switch_to: the vertices the old and new regions share turn from their
   values now to the new table's. Only the shared vertices' values now are computed; a
   value not rotating takes its norm, angle and start value from the tables (the
   library's sqrt, atan2, cos and sin of it, done at generation), and one still rotating
   is known in polar form and is itself the new rotation's start value. */
static void formation_switch(formation_state* state, uint32_t region, int label, double t) {
  formation_rotation old_rotation[4];
  int m, k, old_ring[4], old_sector[4];
  bool any = false;
  const uint32_t old = state->region, old_table = state->table;
  const bool was_rotating = t < state->rotation_end;
  const double fraction = was_rotating ? formation_fraction(state, t) : 0;
  for (k = 0; k < 4; ++k) {
    old_rotation[k] = state->rotation[k];
    formation_corner(old, k, &old_ring[k], &old_sector[k]);
  }
  formation_start(state, region, label, t);
  if (formation_transition_time == 0) return;
  for (m = 0; m < 4; ++m) {
    int ring, sector;
    formation_corner(region, m, &ring, &sector);
    for (k = 0; k < 4; ++k) {
      const double* to = formation_u[state->table][m];
      formation_rotation* rotation = &state->rotation[m];
      const formation_rotation* before = &old_rotation[k];
      const bool turning = was_rotating && before->active;
      double from[2], to_angle;
      if (old_ring[k] != ring || old_sector[k] != sector) continue;
      if (turning) {
        formation_rotated(before, fraction, from);
      } else {
        from[0] = formation_u[old_table][k][0];
        from[1] = formation_u[old_table][k][1];
      }
      if (from[0] == to[0] && from[1] == to[1]) break;
      rotation->active = true;
      rotation->from_radius =
          turning ? formation_radius_at(before, fraction) : formation_u_radius[old_table][k];
      rotation->to_radius = formation_u_radius[state->table][m];
      /* A zero value has no direction: the rotation then only scales along the other's. */
      to_angle = formation_u_angle[state->table][m];
      rotation->from_angle =
          rotation->from_radius > 0
              ? (turning ? formation_angle_at(before, fraction) : formation_u_angle[old_table][k])
              : to_angle;
      if (rotation->to_radius == 0) to_angle = rotation->from_angle;
      rotation->sweep = formation_turn(to_angle - rotation->from_angle);
      if (turning) {
        rotation->start[0] = from[0];
        rotation->start[1] = from[1];
      } else if (rotation->from_radius > 0) {
        rotation->start[0] = formation_u_start[old_table][k][0];
        rotation->start[1] = formation_u_start[old_table][k][1];
      } else {
        rotation->start[0] = rotation->from_radius * cos(rotation->from_angle);
        rotation->start[1] = rotation->from_radius * sin(rotation->from_angle);
      }
      any = true;
      break;
    }
  }
  if (any) state->rotation_end = t + formation_transition_time;
}

/* The detector's events of entering `region` (d_i_j, then Ob; d_out beyond the horizon)
   and the controller's label; false, with the status set, when the controller stops. */
static bool formation_enter(formation_state* state, uint32_t region, double t) {
  int label;
  if (region == FORMATION_OUTSIDE) {
    if (!formation_loop_step(&state->loop, (formation_loop_event)formation_outside_event)) {
      state->status = FORMATION_EVENT_REJECTED;
      return false;
    }
  } else if (!formation_loop_step(&state->loop,
                                  (formation_loop_event)formation_detection[region]) ||
             (formation_obstacle[region] &&
              !formation_loop_step(&state->loop, (formation_loop_event)formation_obstacle_event))) {
    state->status = FORMATION_EVENT_REJECTED;
    return false;
  }
  label = formation_decision[state->loop.current];
  if (label == FORMATION_NO_LABEL_YET || region == FORMATION_OUTSIDE) {
    state->status = FORMATION_NO_LABEL;
    return false;
  }
  formation_loop_step(&state->loop, (formation_loop_event)formation_label_event[label]);
  if (state->started) {
    formation_switch(state, region, label, t);
  } else {
    formation_start(state, region, label, t);
    state->started = true;
  }
  return true;
}

void formation_init(formation_state* state) {
  int m;
  formation_loop_init(&state->loop);
  state->status = formation_start_ranked ? FORMATION_RUNNING : FORMATION_NO_RANK_AT_START;
  state->started = false;
  state->region = FORMATION_OUTSIDE;
  state->label = FORMATION_NO_LABEL_YET;
  state->table = 0;
  for (m = 0; m < 4; ++m) {
    formation_rotation* rotation = &state->rotation[m];
    rotation->active = false;
    rotation->from_radius = rotation->to_radius = rotation->from_angle = rotation->sweep = 0;
    rotation->start[0] = rotation->start[1] = 0;
  }
  state->rotation_start = state->rotation_end = 0;
}

formation_status formation_step(formation_state* state, double t, double x, double y,
                                double* ux, double* uy) {
  double r, theta, middle, offset, lambda_r, lambda_theta, inner, low, w[4], u[4][2];
  int ring, sector;
  uint32_t region;
  *ux = 0;
  *uy = 0;
  if (state->status != FORMATION_RUNNING) return state->status;
  formation_polar(x, y, &r, &theta);
  region = formation_locate(r, theta);
  if ((!state->started || region != state->region) && !formation_enter(state, region, t))
    return state->status;
  /* Actuator::control: local coordinates measured from the sector's middle, clamped. */
  ring = (int)(state->region / FORMATION_NUM_SECTORS);
  sector = (int)(state->region % FORMATION_NUM_SECTORS);
  middle = formation_sector_width * sector + formation_sector_width / 2;
  offset = theta - middle;
  if (offset > formation_pi)
    offset -= formation_two_pi;
  else if (offset < -formation_pi)
    offset += formation_two_pi;
  lambda_r = formation_clamp01((r - formation_ring_width * ring) / formation_ring_width);
  lambda_theta = formation_clamp01(0.5 + offset / formation_sector_width);
  inner = 1 - lambda_r;
  low = 1 - lambda_theta;
  w[0] = inner * low;
  w[1] = lambda_r * low;
  w[2] = inner * lambda_theta;
  w[3] = lambda_r * lambda_theta;
  formation_vertex_values(state, t, u);
  *ux = w[0] * u[0][0] + w[1] * u[1][0] + w[2] * u[2][0] + w[3] * u[3][0];
  *uy = w[0] * u[0][1] + w[1] * u[1][1] + w[2] * u[2][1] + w[3] * u[3][1];
  return FORMATION_RUNNING;
}

bool formation_rotating(const formation_state* state, double t) {
  return t < state->rotation_end;
}
)";
  return out;
}

}  // namespace

std::vector<des::GeneratedFile> generate_formation_c(const FormationModel& model,
                                                     const des::Automaton& supervisor) {
  if (supervisor.num_states() == 0 || supervisor.initial_state() == des::kNoState)
    throw des::ModelError("des codegen --formation: the supervisor '" + supervisor.name() +
                          "' of scenario '" + model.scenario().name +
                          "' is empty: the formation cannot be forced, so there is no controller "
                          "to generate");
  const ControlPolicy policy(model.plant(), supervisor);
  std::vector<des::GeneratedFile> files = des::generate_c(policy.closed_loop(), kLoopPrefix);
  files.push_back({"formation.h", header(model, supervisor)});
  files.push_back({"formation.c", source(model, supervisor, policy)});
  return files;
}

}  // namespace abstraction
