// Scenario files (SCENARIO_FORMAT.md): JSON text -> sim::Scenario.
//
// mfp-sim is built with -fno-exceptions, where anything in nlohmann-json that
// would throw aborts instead. So nothing here may make it throw: the text is
// parsed with allow_exceptions off (after a SAX pass that finds syntax errors
// with their position, duplicate keys and absurd nesting), every value's type
// is checked before it is read, members are found with find(), and arrays
// are only indexed below their size.
//
// Numbers are converted to fixed point with mfp_fixed_from_double_checked.
// Times become frames in integer arithmetic (seconds * 65536 is exact in
// double, then rounded once), so a scenario gives the same frames on every
// compiler, flag set and CPU. The only libm calls are the sine and cosine of
// a box's axis-angle rotation.
#include "scenario_json.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <algorithm>
#include <initializer_list>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

namespace sim {
namespace {

using json = nlohmann::json;

constexpr mfp_fixed M(int32_t metres) { return metres * MFP_FIXED_ONE; }

// Sizes beyond any sensible scenario: refused before anything is allocated.
constexpr int64_t kMaxFrames = 1000000;
constexpr int64_t kMaxCharacters = 10000;
constexpr int64_t kMaxShapes = 100000;
constexpr int64_t kMaxEvents = 100000;
constexpr int64_t kMaxSegments = 100000;
constexpr int64_t kMaxGridSide = 4096;
constexpr int64_t kMaxGridCells = 4194304;  // 2048 x 2048
constexpr int64_t kMaxVertices = 1000000;
constexpr int64_t kMaxIndices = 3000000;
constexpr size_t kMaxDepth = 64;
constexpr long kMaxFileBytes = 64L << 20;

// ------------------------------------------------------------------ paths

bool is_identifier(const std::string &k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return !(k[0] >= '0' && k[0] <= '9');
}

// $.a.b for identifiers, $["odd key"] otherwise (with " and \ escaped).
std::string key_path(const std::string &parent, const std::string &key) {
  if (is_identifier(key)) return parent + "." + key;
  std::string quoted = "[\"";
  for (char c : key) {
    if (c == '"' || c == '\\') quoted += '\\';
    if ((unsigned char)c < 0x20) {
      char buf[8];
      snprintf(buf, sizeof buf, "\\u%04x", (unsigned)(unsigned char)c);
      quoted += buf;
    } else {
      quoted += c;
    }
  }
  return parent + quoted + "\"]";
}

std::string index_path(const std::string &parent, size_t i) { return parent + "[" + std::to_string(i) + "]"; }

std::string number_text(double v) {
  char buf[40];
  snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string fixed_text(mfp_fixed v) { return number_text(mfp_fixed_to_double(v)); }

// ------------------------------------------------------ the syntax pass

// A SAX handler that builds nothing: it finds the first syntax error (with
// the byte position nlohmann reports, turned into a line and column), a
// duplicate key (which the DOM parser would silently resolve to the last),
// and nesting deeper than any scenario needs.
class SyntaxCheck {
 public:
  explicit SyntaxCheck(const std::string &text) : text_(text) {}

  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(json::number_integer_t) { return value(); }
  bool number_unsigned(json::number_unsigned_t) { return value(); }
  bool number_float(json::number_float_t, const json::string_t &) { return value(); }
  bool string(json::string_t &) { return value(); }
  bool binary(json::binary_t &) { return value(); }
  bool start_object(std::size_t) { return value() && push(true); }
  bool end_object() {
    if (!stack_.empty()) stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) { return value() && push(false); }
  bool end_array() {
    if (!stack_.empty()) stack_.pop_back();
    return true;
  }
  bool key(json::string_t &k) {
    if (stack_.empty()) return true;
    Level &top = stack_.back();
    if (!top.keys.insert(k).second) {
      error_ = key_path(container_path(stack_.size() - 1), k) + ": duplicate key";
      return false;
    }
    top.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string &, const json::exception &ex) {
    // position counts the bytes read, the offending one included (one past
    // the end at end of input).
    size_t at = position > 0 ? position - 1 : 0;
    if (at > text_.size()) at = text_.size();
    size_t line = 1, line_start = 0;
    for (size_t k = 0; k < at; ++k)
      if (text_[k] == '\n') ++line, line_start = k + 1;
    const size_t column = at - line_start + 1;
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line
    // 1, column 2: syntax error while parsing value - ...": keep what follows
    // the location; "[json.exception.out_of_range.406] number overflow
    // parsing '1e999'": keep what follows the id.
    std::string what = ex.what();
    if (what.compare(0, 1, "[") == 0 && what.find("] ") != std::string::npos) what = what.substr(what.find("] ") + 2);
    if (what.compare(0, 11, "parse error") == 0 && what.find(": ") != std::string::npos)
      what = what.substr(what.find(": ") + 2);
    error_ = "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what;
    return false;
  }

  const std::string &error() const { return error_; }

 private:
  struct Level {
    bool object;
    std::set<std::string> keys;
    std::string key;
    size_t count = 0;  // array elements begun
  };

  // The path of the container at stack_[depth].
  std::string container_path(size_t depth) const {
    std::string p = "$";
    for (size_t i = 0; i < depth; ++i)
      p = stack_[i].object ? key_path(p, stack_[i].key) : index_path(p, stack_[i].count - 1);
    return p;
  }

  bool value() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().count;
    return true;
  }

  bool push(bool object) {
    if (stack_.size() >= kMaxDepth) {
      error_ = container_path(stack_.size()) + ": nested deeper than " + std::to_string(kMaxDepth) + " levels";
      return false;
    }
    Level l;
    l.object = object;
    stack_.push_back(std::move(l));
    return true;
  }

  const std::string &text_;
  std::vector<Level> stack_;
  std::string error_;
};

// ------------------------------------------------------------- the schema

// A range for a fixed-point value, checked after conversion.
struct Bound {
  bool has_lo;
  mfp_fixed lo;
  bool lo_open;
  bool has_hi;
  mfp_fixed hi;
  bool hi_open;
};

constexpr Bound kAnyValue = {false, 0, false, false, 0, false};
constexpr Bound kLength = {true, 0, false, true, M(MFP_MAX_LENGTH), false};        // 0..64
constexpr Bound kPositiveLength = {true, 0, true, true, M(MFP_MAX_LENGTH), false};  // (0, 64]
constexpr Bound kOffset = {true, -M(MFP_MAX_LENGTH), false, true, M(MFP_MAX_LENGTH), false};
constexpr Bound kCoordinate = {true, -M(MFP_MAX_COORDINATE), false, true, M(MFP_MAX_COORDINATE), false};
constexpr Bound kExtent = {true, 0, true, true, M(MFP_MAX_COORDINATE), false};
constexpr Bound kUnit = {true, 0, false, true, MFP_FIXED_ONE, false};
constexpr Bound kDt = {true, 0, true, true, MFP_FIXED_ONE, false};
constexpr Bound kAngle180 = {true, 0, false, true, M(180), false};
constexpr Bound kAngle89 = {true, 0, false, true, M(89), false};
constexpr Bound kAngle90 = {true, 0, false, true, M(90), false};
constexpr Bound kTurnRate3600 = {true, 0, false, true, M(3600), false};  // deg/s

enum class VecKind { kPosition, kOffset, kDirection, kAny };

const char *const kLimbNames[MFP_LIMB_COUNT] = {"left_foot", "right_foot", "left_hand", "right_hand"};

struct NamedKind {
  const char *name;
  int kind;
};

const NamedKind kGaitKinds[] = {
    {"walk", (int)GaitKind::kWalk},
    {"run", (int)GaitKind::kRun},
    {"idle", (int)GaitKind::kIdle},
    {"turn", (int)GaitKind::kTurn},
    {"quadruped_walk", (int)GaitKind::kQuadrupedWalk},
    {"climb", (int)GaitKind::kClimb},
};

const NamedKind kEventKinds[] = {
    {"enable_plant", (int)EventKind::kEnablePlant}, {"disable_plant", (int)EventKind::kDisablePlant},
    {"pelvis_on", (int)EventKind::kPelvisOn},       {"pelvis_off", (int)EventKind::kPelvisOff},
    {"set_up", (int)EventKind::kSetUp},             {"set_active", (int)EventKind::kSetActive},
};

// mfp_limb_def's fields by their C names, with the ranges the library
// documents (capi/include/mfp.h).
struct LimbFixedField {
  const char *name;
  mfp_fixed mfp_limb_def::*member;
  Bound bound;
};
struct LimbFlagField {
  const char *name;
  int32_t mfp_limb_def::*member;
};
struct LimbVecField {
  const char *name;
  mfp_vec3 mfp_limb_def::*member;
  VecKind kind;
};

const LimbFixedField kLimbFixed[] = {
    {"disable_plant_distance", &mfp_limb_def::disable_plant_distance, kLength},
    {"disable_plant_angle", &mfp_limb_def::disable_plant_angle, kAngle180},
    {"foot_offset_distance", &mfp_limb_def::foot_offset_distance, kLength},
    {"foot_length", &mfp_limb_def::foot_length, kPositiveLength},
    {"foot_half_width", &mfp_limb_def::foot_half_width, kPositiveLength},
    {"foot_height", &mfp_limb_def::foot_height, kLength},
    {"foot_rotation_limit", &mfp_limb_def::foot_rotation_limit, kAngle89},
    {"transition_time", &mfp_limb_def::transition_time, kLength},
    {"extra_ray_distance", &mfp_limb_def::extra_ray_distance, kLength},
    {"foot_ground_threshold", &mfp_limb_def::foot_ground_threshold, kLength},
    {"extra_ray_distance_min", &mfp_limb_def::extra_ray_distance_min, kLength},
    {"extra_ray_distance_max", &mfp_limb_def::extra_ray_distance_max, kLength},
    {"leg_soften", &mfp_limb_def::leg_soften, kUnit},
    {"foot_radius", &mfp_limb_def::foot_radius, kLength},
    {"height_smoothing_time", &mfp_limb_def::height_smoothing_time, kLength},
    {"rotation_smoothing_time", &mfp_limb_def::rotation_smoothing_time, kLength},
    {"disable_plant_speed", &mfp_limb_def::disable_plant_speed, kLength},
};
const LimbFlagField kLimbFlags[] = {
    {"plant_foot", &mfp_limb_def::plant_foot},
    {"auto_extra_ray_distance", &mfp_limb_def::auto_extra_ray_distance},
    {"debug_rays", &mfp_limb_def::debug_rays},
    {"solve_leg", &mfp_limb_def::solve_leg},
    {"sole_on_slope", &mfp_limb_def::sole_on_slope},
};
// transition_curve's values by name; its integer is accepted too.
const NamedKind kTransitionCurves[] = {{"linear", 0}, {"smoothstep", 1}};
const LimbVecField kLimbVecs[] = {
    {"forward", &mfp_limb_def::forward, VecKind::kDirection},
    {"up", &mfp_limb_def::up, VecKind::kDirection},
    {"ik_hint_offset", &mfp_limb_def::ik_hint_offset, VecKind::kOffset},
};

class Loader {
 public:
  bool load(const json &doc, Scenario *s);
  const std::string &error() const { return error_; }

 private:
  bool reject(const std::string &path, const std::string &message) {
    if (error_.empty()) error_ = path + ": " + message;
    return false;
  }

  static const json *find(const json &object, const char *key) {
    json::const_iterator it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  // Must be an object whose keys are all in `allowed`.
  bool object(const json &v, const std::string &path, std::initializer_list<const char *> allowed) {
    if (!v.is_object()) return reject(path, "must be an object");
    for (json::const_iterator it = v.begin(); it != v.end(); ++it) {
      bool known = false;
      for (const char *a : allowed) known = known || it.key() == a;
      if (!known) {
        std::string list;
        for (const char *a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        return reject(key_path(path, it.key()), "unknown key (expected one of: " + list + ")");
      }
    }
    return true;
  }

  bool array(const json &v, const std::string &path, int64_t min_size, int64_t max_size) {
    if (!v.is_array()) return reject(path, "must be an array");
    const int64_t n = (int64_t)v.size();
    if (n < min_size)
      return reject(path, min_size == 1 ? "must not be empty"
                                      : "must have at least " + std::to_string(min_size) + " entries (has " +
                                            std::to_string(n) + ")");
    if (n > max_size)
      return reject(path, "must have at most " + std::to_string(max_size) + " entries (has " + std::to_string(n) + ")");
    return true;
  }

  bool number(const json &v, const std::string &path, double *out) {
    if (!v.is_number()) return reject(path, "must be a number");
    *out = v.get<double>();
    return true;
  }

  bool fixed(const json &v, const std::string &path, const Bound &b, mfp_fixed *out) {
    double d = 0;
    if (!number(v, path, &d)) return false;
    mfp_fixed f = 0;
    if (mfp_fixed_from_double_checked(d, &f) != MFP_OK)
      return reject(path, "out of the fixed-point range -32768..32767.99998 (got " + number_text(d) + ")");
    const std::string got = " (got " + number_text(d) + ")";
    if (b.has_lo && (b.lo_open ? f <= b.lo : f < b.lo))
      return reject(path, std::string("must be ") + (b.lo_open ? "> " : ">= ") + fixed_text(b.lo) + got);
    if (b.has_hi && (b.hi_open ? f >= b.hi : f > b.hi))
      return reject(path, std::string("must be ") + (b.hi_open ? "< " : "<= ") + fixed_text(b.hi) + got);
    *out = f;
    return true;
  }

  bool integer(const json &v, const std::string &path, int64_t lo, int64_t hi, int64_t *out) {
    int64_t i = 0;
    if (v.is_number_unsigned()) {
      const uint64_t u = v.get<uint64_t>();
      i = u > (uint64_t)INT64_MAX ? INT64_MAX : (int64_t)u;
    } else if (v.is_number_integer()) {
      i = v.get<int64_t>();
    } else if (v.is_number_float()) {
      const double d = v.get<double>();
      if (!(d >= -9.0e15 && d <= 9.0e15) || d != floor(d)) return reject(path, "must be an integer");
      i = (int64_t)d;
    } else {
      return reject(path, "must be an integer");
    }
    if (i < lo) return reject(path, "must be >= " + std::to_string(lo) + " (got " + std::to_string(i) + ")");
    if (i > hi) return reject(path, "must be <= " + std::to_string(hi) + " (got " + std::to_string(i) + ")");
    *out = i;
    return true;
  }

  bool int32(const json &v, const std::string &path, int64_t lo, int64_t hi, int32_t *out) {
    int64_t i = 0;
    if (!integer(v, path, lo, hi, &i)) return false;
    *out = (int32_t)i;
    return true;
  }

  // true/false, or 0/1 as the C structs have them.
  bool flag(const json &v, const std::string &path, int32_t *out) {
    if (v.is_boolean()) {
      *out = v.get<bool>() ? 1 : 0;
      return true;
    }
    if (v.is_number_unsigned() && v.get<uint64_t>() <= 1) {
      *out = (int32_t)v.get<uint64_t>();
      return true;
    }
    return reject(path, "must be true or false (or 0 or 1)");
  }

  bool text(const json &v, const std::string &path, std::string *out) {
    if (!v.is_string()) return reject(path, "must be a string");
    *out = v.get<std::string>();
    return true;
  }

  bool vec3(const json &v, const std::string &path, VecKind kind, mfp_vec3 *out) {
    if (!v.is_array() || v.size() != 3) return reject(path, "must be an array of 3 numbers [x, y, z]");
    const Bound &b = kind == VecKind::kPosition ? kCoordinate : kind == VecKind::kOffset ? kOffset : kAnyValue;
    mfp_fixed c[3] = {0, 0, 0};
    for (size_t i = 0; i < 3; ++i)
      if (!fixed(v[i], index_path(path, i), b, &c[i])) return false;
    if (kind == VecKind::kDirection && c[0] == 0 && c[1] == 0 && c[2] == 0)
      return reject(path, "must not be the zero vector");
    *out = {c[0], c[1], c[2]};
    return true;
  }

  bool named(const json &v, const std::string &path, const NamedKind *kinds, size_t count, int *out) {
    std::string name;
    if (!text(v, path, &name)) return false;
    std::string list;
    for (size_t i = 0; i < count; ++i) {
      if (name == kinds[i].name) {
        *out = kinds[i].kind;
        return true;
      }
      list += (i ? (i + 1 == count ? " or " : ", ") : "") + std::string(kinds[i].name);
    }
    return reject(path, "unknown value \"" + name + "\" (expected " + list + ")");
  }

  bool limb_name(const json &v, const std::string &path, int32_t *out) {
    NamedKind kinds[MFP_LIMB_COUNT];
    for (int i = 0; i < MFP_LIMB_COUNT; ++i) kinds[i] = {kLimbNames[i], i};
    int id = 0;
    if (!named(v, path, kinds, MFP_LIMB_COUNT, &id)) return false;
    *out = id;
    return true;
  }

  // Seconds -> a frame, rounded to nearest: exact integer arithmetic after
  // one rounding of seconds to Q16.
  bool seconds_to_frame(const json &v, const std::string &path, int64_t *frame) {
    double s = 0;
    if (!number(v, path, &s)) return false;
    if (!(s >= 0)) return reject(path, "must be >= 0 (got " + number_text(s) + ")");
    if (s > 1.0e7) return reject(path, "must be <= 10000000 s (got " + number_text(s) + ")");
    const int64_t q = (int64_t)llround(s * 65536.0);
    *frame = (q + dt_ / 2) / dt_;
    return true;
  }

  // "time" (s) or "frame" in o: exactly one.
  bool event_frame(const json &o, const std::string &path, int64_t *frame) {
    const json *t = find(o, "time"), *f = find(o, "frame");
    if (t && f) return reject(path, "give either \"time\" or \"frame\", not both");
    if (!t && !f) return reject(key_path(path, "time"), "required value missing (or \"frame\")");
    if (t) {
      if (!seconds_to_frame(*t, key_path(path, "time"), frame)) return false;
    } else if (!integer(*f, key_path(path, "frame"), 0, kMaxFrames, frame)) {
      return false;
    }
    if (*frame >= frames_)
      return reject(path, "at frame " + std::to_string(*frame) + ", after the end of the run (" +
                            std::to_string(frames_) + " frames)");
    return true;
  }

  bool rotation(const json &v, const std::string &path, mfp_quat *out);
  bool shape(const json &v, const std::string &path, Shape *out);
  bool plane(const json &v, const std::string &path, Shape *out);
  bool box(const json &v, const std::string &path, Shape *out);
  bool heightfield(const json &v, const std::string &path, Shape *out);
  bool mesh(const json &v, const std::string &path, Shape *out);
  bool rig(const json &v, const std::string &path, Rig *out);
  bool gait(const json &v, const std::string &path, Gait *out);
  bool pelvis(const json &v, const std::string &path, mfp_pelvis_def *out);
  bool limb_fields(const json &v, const std::string &path, bool with_limb, mfp_limb_def *d);
  bool limb_pair_check(const mfp_limb_def &d, const std::string &path);
  bool transition_curve(const json &v, const std::string &path, int32_t *out);
  bool bounds(const json &v, const std::string &path, Bounds *out);
  bool layer_mask(const json &v, const std::string &path, uint32_t *out);
  bool event(const json &v, const std::string &path, const CharacterSpec &c, Event *out);
  bool character(const json &v, const std::string &path, std::vector<CharacterSpec> *out);
  bool segment(const json &v, const std::string &path, const std::vector<CharacterSpec> &chars, Segment *out);

  std::string error_;
  mfp_fixed dt_ = 1092;
  int64_t frames_ = 0;
};

bool Loader::rotation(const json &v, const std::string &path, mfp_quat *out) {
  if (!object(v, path, {"axis", "degrees", "quaternion"})) return false;
  const json *axis = find(v, "axis"), *degrees = find(v, "degrees"), *quat = find(v, "quaternion");
  if (quat) {
    if (axis || degrees) return reject(path, "give either \"axis\" and \"degrees\" or \"quaternion\", not both");
    const std::string qp = key_path(path, "quaternion");
    if (!quat->is_array() || quat->size() != 4) return reject(qp, "must be an array of 4 numbers [x, y, z, w]");
    mfp_fixed c[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < 4; ++i)
      if (!fixed((*quat)[i], index_path(qp, i), kAnyValue, &c[i])) return false;
    int64_t n = 0;
    for (mfp_fixed x : c) {
      if (x > 2 * MFP_FIXED_ONE || x < -2 * MFP_FIXED_ONE) return reject(qp, "must be a unit quaternion");
      n += (int64_t)x * x;
    }
    const int64_t one = (int64_t)1 << 32;
    if (n < one * 81 / 100 || n > one * 121 / 100)
      return reject(qp, "must be a unit quaternion (length within 10% of 1)");
    *out = {c[0], c[1], c[2], c[3]};
    return true;
  }
  if (!axis) return reject(key_path(path, "axis"), "required value missing");
  if (!degrees) return reject(key_path(path, "degrees"), "required value missing");
  const std::string ap = key_path(path, "axis");
  if (!axis->is_array() || axis->size() != 3) return reject(ap, "must be an array of 3 numbers [x, y, z]");
  double a[3] = {0, 0, 0}, deg = 0;
  for (size_t i = 0; i < 3; ++i)
    if (!number((*axis)[i], index_path(ap, i), &a[i])) return false;
  if (!number(*degrees, key_path(path, "degrees"), &deg)) return false;
  if (!(deg >= -36000 && deg <= 36000)) return reject(key_path(path, "degrees"), "must be within +-36000");
  double len = 0;
  for (double x : a) {
    if (!(x >= -1.0e9 && x <= 1.0e9)) return reject(ap, "components must be within +-1e9");
    len += x * x;
  }
  len = sqrt(len);
  if (!(len > 1.0e-9)) return reject(ap, "must not be the zero vector");
  const double half = deg * (3.14159265358979323846 / 360.0);
  const double s = sin(half) / len;
  const double q[4] = {a[0] * s, a[1] * s, a[2] * s, cos(half)};
  mfp_fixed c[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    if (mfp_fixed_from_double_checked(q[i], &c[i]) != MFP_OK) return reject(path, "not a rotation");
  *out = {c[0], c[1], c[2], c[3]};
  return true;
}

bool Loader::plane(const json &v, const std::string &path, Shape *out) {
  if (!object(v, path, {"point", "normal"})) return false;
  const json *point = find(v, "point"), *normal = find(v, "normal");
  if (!point) return reject(key_path(path, "point"), "required value missing");
  if (!normal) return reject(key_path(path, "normal"), "required value missing");
  out->kind = ShapeKind::kPlane;
  return vec3(*point, key_path(path, "point"), VecKind::kPosition, &out->point) &&
         vec3(*normal, key_path(path, "normal"), VecKind::kDirection, &out->vector);
}

bool Loader::box(const json &v, const std::string &path, Shape *out) {
  if (!object(v, path, {"center", "half_extents", "rotation"})) return false;
  const json *center = find(v, "center"), *half = find(v, "half_extents"), *rot = find(v, "rotation");
  if (!center) return reject(key_path(path, "center"), "required value missing");
  if (!half) return reject(key_path(path, "half_extents"), "required value missing");
  out->kind = ShapeKind::kBox;
  if (!vec3(*center, key_path(path, "center"), VecKind::kPosition, &out->point)) return false;
  const std::string hp = key_path(path, "half_extents");
  if (!half->is_array() || half->size() != 3) return reject(hp, "must be an array of 3 numbers [x, y, z]");
  mfp_fixed h[3] = {0, 0, 0};
  for (size_t i = 0; i < 3; ++i)
    if (!fixed((*half)[i], index_path(hp, i), kExtent, &h[i])) return false;
  out->vector = {h[0], h[1], h[2]};
  if (rot && !rotation(*rot, key_path(path, "rotation"), &out->rotation)) return false;
  return true;
}

bool Loader::heightfield(const json &v, const std::string &path, Shape *out) {
  if (!object(v, path, {"origin", "cell_size", "columns", "rows", "heights"})) return false;
  for (const char *k : {"origin", "cell_size", "columns", "rows", "heights"})
    if (!find(v, k)) return reject(key_path(path, k), "required value missing");
  out->kind = ShapeKind::kHeightfield;
  if (!vec3(*find(v, "origin"), key_path(path, "origin"), VecKind::kPosition, &out->point)) return false;
  if (!fixed(*find(v, "cell_size"), key_path(path, "cell_size"), kExtent, &out->cell)) return false;
  if (!int32(*find(v, "columns"), key_path(path, "columns"), 2, kMaxGridSide, &out->columns)) return false;
  if (!int32(*find(v, "rows"), key_path(path, "rows"), 2, kMaxGridSide, &out->rows)) return false;
  const int64_t cols = out->columns, rows = out->rows, cells = cols * rows;
  if (cells > kMaxGridCells)
    return reject(path, "columns * rows = " + std::to_string(cells) + ", more than " + std::to_string(kMaxGridCells));
  // The far corner must be inside the world too (mfp_ground_add_heightfield).
  const int64_t far_x = (int64_t)out->point.x + (cols - 1) * out->cell;
  const int64_t far_z = (int64_t)out->point.z + (rows - 1) * out->cell;
  if (far_x > M(MFP_MAX_COORDINATE) || far_z > M(MFP_MAX_COORDINATE))
    return reject(path, "its far corner is beyond 16384 m (origin + (columns - 1, rows - 1) * cell_size)");
  const json &heights = *find(v, "heights");
  const std::string hp = key_path(path, "heights");
  if (!heights.is_array()) return reject(hp, "must be an array of rows * columns numbers (or of rows arrays)");
  const bool nested = heights.size() > 0 && heights[0].is_array();
  if (nested && (int64_t)heights.size() != rows)
    return reject(hp, "has " + std::to_string(heights.size()) + " rows, but rows = " + std::to_string(rows));
  if (!nested && (int64_t)heights.size() != cells)
    return reject(hp, "has " + std::to_string(heights.size()) + " values, but columns * rows = " +
                        std::to_string(cols) + " * " + std::to_string(rows) + " = " + std::to_string(cells));
  out->heights.clear();
  out->heights.reserve((size_t)cells);
  for (size_t r = 0; r < (size_t)(nested ? rows : 1); ++r) {
    const json &list = nested ? heights[r] : heights;
    const std::string lp = nested ? index_path(hp, r) : hp;
    if (nested && (!list.is_array() || (int64_t)list.size() != cols))
      return reject(lp, list.is_array() ? "has " + std::to_string(list.size()) +
                                            " values, but columns = " + std::to_string(cols)
                                      : "must be an array of columns numbers");
    for (size_t k = 0; k < list.size(); ++k) {
      mfp_fixed h = 0;
      const std::string ep = index_path(lp, k);
      if (!fixed(list[k], ep, kCoordinate, &h)) return false;
      const int64_t y = (int64_t)out->point.y + h;
      if (y > M(MFP_MAX_COORDINATE) || y < -M(MFP_MAX_COORDINATE))
        return reject(ep, "origin y + height is beyond +-16384 m");
      out->heights.push_back(h);
    }
  }
  return true;
}

bool Loader::mesh(const json &v, const std::string &path, Shape *out) {
  if (!object(v, path, {"vertices", "indices"})) return false;
  const json *vertices = find(v, "vertices"), *indices = find(v, "indices");
  if (!vertices) return reject(key_path(path, "vertices"), "required value missing");
  if (!indices) return reject(key_path(path, "indices"), "required value missing");
  out->kind = ShapeKind::kMesh;
  const std::string vp = key_path(path, "vertices"), ip = key_path(path, "indices");
  if (!array(*vertices, vp, 1, kMaxVertices)) return false;
  out->vertices.resize(vertices->size());
  for (size_t i = 0; i < vertices->size(); ++i)
    if (!vec3((*vertices)[i], index_path(vp, i), VecKind::kPosition, &out->vertices[i])) return false;
  if (!indices->is_array() || indices->empty())
    return reject(ip, "must be a non-empty array of vertex indices (or of [a, b, c] triangles)");
  const bool nested = (*indices)[0].is_array();
  const int64_t n = (int64_t)indices->size() * (nested ? 3 : 1);
  if (n > kMaxIndices) return reject(ip, "more than " + std::to_string(kMaxIndices) + " indices");
  if (!nested && n % 3 != 0)
    return reject(ip, "has " + std::to_string(n) + " indices, not a multiple of 3 (one triangle per three)");
  const int64_t vertex_count = (int64_t)out->vertices.size();
  out->indices.clear();
  out->indices.reserve((size_t)n);
  for (size_t t = 0; t < indices->size(); ++t) {
    const json &e = (*indices)[t];
    const std::string tp = index_path(ip, t);
    if (nested && (!e.is_array() || e.size() != 3)) return reject(tp, "must be a triangle [a, b, c]");
    for (size_t k = 0; k < (nested ? 3u : 1u); ++k) {
      const json &x = nested ? e[k] : e;
      const std::string xp = nested ? index_path(tp, k) : tp;
      int64_t index = 0;
      if (!integer(x, xp, INT32_MIN, INT32_MAX, &index)) return false;
      if (index < 0 || index >= vertex_count)
        return reject(xp, "vertex index " + std::to_string(index) + " out of range (" + std::to_string(vertex_count) +
                            " vertices: 0.." + std::to_string(vertex_count - 1) + ")");
      out->indices.push_back((int32_t)index);
    }
  }
  return true;
}

bool Loader::shape(const json &v, const std::string &path, Shape *out) {
  if (!object(v, path, {"plane", "box", "heightfield", "mesh", "layer", "velocity"})) return false;
  int kinds = 0;
  for (const char *k : {"plane", "box", "heightfield", "mesh"}) kinds += find(v, k) ? 1 : 0;
  if (kinds != 1) return reject(path, "needs exactly one of \"plane\", \"box\", \"heightfield\" or \"mesh\"");
  if (const json *layer = find(v, "layer"))
    if (!int32(*layer, key_path(path, "layer"), 0, 31, &out->layer)) return false;
  if (const json *velocity = find(v, "velocity"))
    if (!vec3(*velocity, key_path(path, "velocity"), VecKind::kOffset, &out->velocity)) return false;
  if (const json *p = find(v, "plane")) return plane(*p, key_path(path, "plane"), out);
  if (const json *b = find(v, "box")) return box(*b, key_path(path, "box"), out);
  if (const json *h = find(v, "heightfield")) return heightfield(*h, key_path(path, "heightfield"), out);
  return mesh(*find(v, "mesh"), key_path(path, "mesh"), out);
}

bool Loader::rig(const json &v, const std::string &path, Rig *out) {
  if (!object(v, path, {"hip_height", "knee_height", "hip_width", "body_length", "ankle_drop"})) return false;
  struct Field {
    const char *name;
    mfp_fixed Rig::*member;
    Bound bound;
  };
  const Field fields[] = {
      {"hip_height", &Rig::hip_height, kPositiveLength}, {"knee_height", &Rig::knee_height, kPositiveLength},
      {"hip_width", &Rig::hip_width, kLength},           {"body_length", &Rig::body_length, kLength},
      {"ankle_drop", &Rig::ankle_drop, kLength},
  };
  for (const Field &f : fields)
    if (const json *x = find(v, f.name))
      if (!fixed(*x, key_path(path, f.name), f.bound, &(out->*f.member))) return false;
  if (out->knee_height >= out->hip_height)
    return reject(key_path(path, find(v, "knee_height") ? "knee_height" : "hip_height"),
                "knee_height (" + fixed_text(out->knee_height) + ") must be below hip_height (" +
                    fixed_text(out->hip_height) + ")");
  return true;
}

bool Loader::gait(const json &v, const std::string &path, Gait *out) {
  if (!object(v, path, {"kind", "start", "heading", "speed", "period", "lift", "slide", "turn_rate", "carry"}))
    return false;
  if (const json *c = find(v, "carry"))
    if (!vec3(*c, key_path(path, "carry"), VecKind::kOffset, &out->carry)) return false;
  if (const json *k = find(v, "kind")) {
    int kind = 0;
    if (!named(*k, key_path(path, "kind"), kGaitKinds, sizeof kGaitKinds / sizeof kGaitKinds[0], &kind)) return false;
    out->kind = (GaitKind)kind;
  }
  if (const json *x = find(v, "start"))
    if (!vec3(*x, key_path(path, "start"), VecKind::kPosition, &out->start)) return false;
  struct Field {
    const char *name;
    mfp_fixed Gait::*member;
    Bound bound;
  };
  const Field fields[] = {
      {"heading", &Gait::heading, kAnyValue},  {"speed", &Gait::speed, kLength},
      {"period", &Gait::period, kPositiveLength}, {"lift", &Gait::lift, kLength},
      {"slide", &Gait::slide, kUnit},          {"turn_rate", &Gait::turn_rate, kAnyValue},
  };
  for (const Field &f : fields)
    if (const json *x = find(v, f.name))
      if (!fixed(*x, key_path(path, f.name), f.bound, &(out->*f.member))) return false;
  return true;
}

bool Loader::pelvis(const json &v, const std::string &path, mfp_pelvis_def *out) {
  if (!object(v, path, {"adjust_vertically", "damp", "max_leg_length", "min_leg_length", "adjust_speed", "max_offset",
                        "damp_time", "align_body", "align_speed", "align_limit"}))
    return false;
  // The ranges mfp_pelvis_def documents (capi/include/mfp.h).
  const struct {
    const char *name;
    int32_t mfp_pelvis_def::*member;
  } flags[] = {{"adjust_vertically", &mfp_pelvis_def::adjust_vertically},
               {"damp", &mfp_pelvis_def::damp},
               {"align_body", &mfp_pelvis_def::align_body}};
  const struct {
    const char *name;
    mfp_fixed mfp_pelvis_def::*member;
    Bound bound;
  } fields[] = {{"max_leg_length", &mfp_pelvis_def::max_leg_length, kPositiveLength},
                {"min_leg_length", &mfp_pelvis_def::min_leg_length, kLength},
                {"adjust_speed", &mfp_pelvis_def::adjust_speed, kLength},
                {"max_offset", &mfp_pelvis_def::max_offset, kLength},
                {"damp_time", &mfp_pelvis_def::damp_time, kLength},
                {"align_speed", &mfp_pelvis_def::align_speed, kTurnRate3600},
                {"align_limit", &mfp_pelvis_def::align_limit, kAngle90}};
  for (const auto &f : flags)
    if (const json *x = find(v, f.name))
      if (!flag(*x, key_path(path, f.name), &(out->*f.member))) return false;
  for (const auto &f : fields)
    if (const json *x = find(v, f.name))
      if (!fixed(*x, key_path(path, f.name), f.bound, &(out->*f.member))) return false;
  if (out->min_leg_length > out->max_leg_length)
    return reject(key_path(path, find(v, "min_leg_length") ? "min_leg_length" : "max_leg_length"),
                "min_leg_length (" + fixed_text(out->min_leg_length) + ") must be <= max_leg_length (" +
                    fixed_text(out->max_leg_length) + ")");
  return true;
}

// The limb fields present in v onto *d. with_limb: v is a "limbs" entry
// (it may, and must, name its limb); otherwise "limb_defaults".
bool Loader::limb_fields(const json &v, const std::string &path, bool with_limb, mfp_limb_def *d) {
  if (!v.is_object()) return reject(path, "must be an object");
  for (json::const_iterator it = v.begin(); it != v.end(); ++it) {
    const std::string &k = it.key();
    const std::string kp = key_path(path, k);
    bool done = false;
    if (k == "limb" && with_limb) continue;  // read by the caller
    if (k == "transition_curve") {
      if (!transition_curve(it.value(), kp, &d->transition_curve)) return false;
      continue;
    }
    for (const LimbFixedField &f : kLimbFixed)
      if (k == f.name) {
        if (!fixed(it.value(), kp, f.bound, &(d->*f.member))) return false;
        done = true;
      }
    for (const LimbFlagField &f : kLimbFlags)
      if (k == f.name) {
        if (!flag(it.value(), kp, &(d->*f.member))) return false;
        done = true;
      }
    for (const LimbVecField &f : kLimbVecs)
      if (k == f.name) {
        if (!vec3(it.value(), kp, f.kind, &(d->*f.member))) return false;
        done = true;
      }
    if (!done) {
      std::string list = with_limb ? "limb" : "";
      for (const LimbFlagField &f : kLimbFlags) list += (list.empty() ? "" : ", ") + std::string(f.name);
      for (const LimbFixedField &f : kLimbFixed) list += ", " + std::string(f.name);
      for (const LimbVecField &f : kLimbVecs) list += ", " + std::string(f.name);
      list += ", transition_curve";
      return reject(kp, "unknown key (expected one of: " + list + ")");
    }
  }
  return true;
}

bool Loader::transition_curve(const json &v, const std::string &path, int32_t *out) {
  if (v.is_string()) {
    for (const NamedKind &c : kTransitionCurves)
      if (v.get<std::string>() == c.name) return *out = c.kind, true;
    return reject(path, "unknown curve \"" + v.get<std::string>() + "\" (expected linear or smoothstep)");
  }
  return int32(v, path, 0, 1, out);
}

bool Loader::limb_pair_check(const mfp_limb_def &d, const std::string &path) {
  if (d.foot_radius > d.foot_height)
    return reject(path, "foot_radius (" + fixed_text(d.foot_radius) + ") must be <= foot_height (" +
                          fixed_text(d.foot_height) + ")");
  if (d.extra_ray_distance_min > d.extra_ray_distance_max)
    return reject(path, "extra_ray_distance_min (" + fixed_text(d.extra_ray_distance_min) +
                          ") must be <= extra_ray_distance_max (" + fixed_text(d.extra_ray_distance_max) + ")");
  return true;
}

bool Loader::layer_mask(const json &v, const std::string &path, uint32_t *out) {
  if (v.is_array()) {
    uint32_t mask = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      int64_t layer = 0;
      if (!integer(v[i], index_path(path, i), 0, 31, &layer)) return false;
      mask |= 1u << layer;
    }
    *out = mask;
    return true;
  }
  if (!v.is_number()) return reject(path, "must be an integer 0..4294967295 or an array of layers 0..31");
  int64_t mask = 0;
  if (!integer(v, path, 0, 0xFFFFFFFFll, &mask)) return false;
  *out = (uint32_t)mask;
  return true;
}

bool Loader::event(const json &v, const std::string &path, const CharacterSpec &c, Event *out) {
  if (!object(v, path, {"time", "frame", "kind", "limb", "speed", "up", "active"})) return false;
  const json *kind = find(v, "kind");
  if (!kind) return reject(key_path(path, "kind"), "required value missing");
  int k = 0;
  if (!named(*kind, key_path(path, "kind"), kEventKinds, sizeof kEventKinds / sizeof kEventKinds[0], &k))
    return false;
  out->kind = (EventKind)k;
  int64_t frame = 0;
  if (!event_frame(v, path, &frame)) return false;
  out->frame = (int32_t)frame;
  const std::string kind_name = kind->get<std::string>();
  const bool plant = out->kind == EventKind::kEnablePlant || out->kind == EventKind::kDisablePlant;
  const bool pelvis_event = out->kind == EventKind::kPelvisOn || out->kind == EventKind::kPelvisOff;
  // Which of the optional keys this kind takes.
  const struct {
    const char *key;
    bool used;
  } uses[] = {{"limb", !pelvis_event},
              {"speed", plant},
              {"up", out->kind == EventKind::kSetUp},
              {"active", out->kind == EventKind::kSetActive}};
  for (const auto &u : uses)
    if (!u.used && find(v, u.key)) return reject(key_path(path, u.key), "not used by " + kind_name);
  if (const json *limb = find(v, "limb")) {
    if (!limb_name(*limb, key_path(path, "limb"), &out->limb)) return false;
    bool present = false;
    for (const mfp_limb_def &d : c.limbs) present = present || d.limb == out->limb;
    if (!present) return reject(key_path(path, "limb"), std::string("the character has no ") + kLimbNames[out->limb]);
  }
  if (const json *speed = find(v, "speed"))
    if (!fixed(*speed, key_path(path, "speed"), kLength, &out->speed)) return false;
  if (out->kind == EventKind::kSetUp) {
    const json *up = find(v, "up");
    if (!up) return reject(key_path(path, "up"), "required value missing");
    if (!vec3(*up, key_path(path, "up"), VecKind::kDirection, &out->up)) return false;
  }
  if (out->kind == EventKind::kSetActive) {
    const json *active = find(v, "active");
    if (!active) return reject(key_path(path, "active"), "required value missing");
    if (!flag(*active, key_path(path, "active"), &out->active)) return false;
  }
  return true;
}

bool Loader::character(const json &v, const std::string &path, std::vector<CharacterSpec> *out) {
  if (!object(v, path, {"name", "rig", "gait", "layer_mask", "pelvis", "limb_defaults", "limbs", "events", "repeat"}))
    return false;
  CharacterSpec c;
  mfp_pelvis_def_default(&c.pelvis);
  bool named_in_file = false;
  if (const json *x = find(v, "name")) {
    if (!text(*x, key_path(path, "name"), &c.name)) return false;
    named_in_file = true;
  }
  if (const json *x = find(v, "rig"))
    if (!rig(*x, key_path(path, "rig"), &c.rig)) return false;
  if (const json *x = find(v, "gait"))
    if (!gait(*x, key_path(path, "gait"), &c.gait)) return false;
  if (const json *x = find(v, "layer_mask"))
    if (!layer_mask(*x, key_path(path, "layer_mask"), &c.layer_mask)) return false;
  if (const json *x = find(v, "pelvis"))
    if (!pelvis(*x, key_path(path, "pelvis"), &c.pelvis)) return false;

  // Limbs: mfp's defaults, then limb_defaults, then each entry's own fields.
  const json *defaults = find(v, "limb_defaults");
  const std::string dp = key_path(path, "limb_defaults");
  mfp_limb_def base;
  mfp_limb_def_default(&base, MFP_LIMB_LEFT_FOOT);
  if (defaults && !limb_fields(*defaults, dp, false, &base)) return false;
  if (const json *limbs = find(v, "limbs")) {
    const std::string lp = key_path(path, "limbs");
    if (!limbs->is_array()) return reject(lp, "must be an array");
    if (limbs->empty() || limbs->size() > MFP_LIMB_COUNT)
      return reject(lp, "must have 1 to 4 limbs (has " + std::to_string(limbs->size()) + ")");
    std::string seen[MFP_LIMB_COUNT];
    for (size_t i = 0; i < limbs->size(); ++i) {
      const json &e = (*limbs)[i];
      const std::string ep = index_path(lp, i);
      if (!e.is_object()) return reject(ep, "must be an object");
      const json *id = find(e, "limb");
      if (!id) return reject(key_path(ep, "limb"), "required value missing");
      int32_t limb = 0;
      if (!limb_name(*id, key_path(ep, "limb"), &limb)) return false;
      if (!seen[limb].empty())
        return reject(key_path(ep, "limb"),
                    std::string("duplicate limb \"") + kLimbNames[limb] + "\" (also " + seen[limb] + ")");
      seen[limb] = ep;
      mfp_limb_def d = base;
      d.limb = limb;
      if (!limb_fields(e, ep, true, &d)) return false;
      if (!limb_pair_check(d, ep)) return false;
      c.limbs.push_back(d);
    }
  } else {
    const bool four = c.gait.kind == GaitKind::kQuadrupedWalk || c.gait.kind == GaitKind::kClimb;
    if (!limb_pair_check(base, defaults ? dp : path)) return false;
    for (int32_t l = 0; l < (four ? 4 : 2); ++l) {
      mfp_limb_def d = base;
      d.limb = l;
      c.limbs.push_back(d);
    }
  }

  if (const json *events = find(v, "events")) {
    const std::string ep = key_path(path, "events");
    if (!array(*events, ep, 0, kMaxEvents)) return false;
    for (size_t i = 0; i < events->size(); ++i) {
      Event e;
      if (!event((*events)[i], index_path(ep, i), c, &e)) return false;
      c.events.push_back(e);
    }
    std::stable_sort(c.events.begin(), c.events.end(),
                     [](const Event &a, const Event &b) { return a.frame < b.frame; });
  }

  // repeat: count copies, each start offset by `offset` from the last.
  int64_t count = 1;
  mfp_vec3 offset = {0, 0, 0};
  if (const json *r = find(v, "repeat")) {
    const std::string rp = key_path(path, "repeat");
    if (!object(*r, rp, {"count", "offset"})) return false;
    const json *n = find(*r, "count"), *o = find(*r, "offset");
    if (!n) return reject(key_path(rp, "count"), "required value missing");
    if (!integer(*n, key_path(rp, "count"), 1, kMaxCharacters, &count)) return false;
    if (o && !vec3(*o, key_path(rp, "offset"), VecKind::kOffset, &offset)) return false;
    const int64_t last[3] = {(int64_t)c.gait.start.x + (count - 1) * offset.x,
                             (int64_t)c.gait.start.y + (count - 1) * offset.y,
                             (int64_t)c.gait.start.z + (count - 1) * offset.z};
    for (int64_t x : last)
      if (x > M(MFP_MAX_COORDINATE) || x < -M(MFP_MAX_COORDINATE))
        return reject(rp, "the last copy starts beyond +-16384 m");
  }
  if ((int64_t)out->size() + count > kMaxCharacters)
    return reject(path, "more than " + std::to_string(kMaxCharacters) + " characters in all");
  for (int64_t k = 0; k < count; ++k) {
    CharacterSpec copy = c;
    copy.gait.start.x = (mfp_fixed)(c.gait.start.x + k * offset.x);
    copy.gait.start.y = (mfp_fixed)(c.gait.start.y + k * offset.y);
    copy.gait.start.z = (mfp_fixed)(c.gait.start.z + k * offset.z);
    if (!named_in_file)
      copy.name = "character " + std::to_string(out->size());
    else if (count > 1)
      copy.name = c.name + " " + std::to_string(k);
    out->push_back(std::move(copy));
  }
  return true;
}

// The bounds present in v onto *out: sole and skate in metres, pop in m/s,
// body in degrees, stretch in limb-frames, each >= 0.
bool Loader::bounds(const json &v, const std::string &path, Bounds *out) {
  if (!object(v, path, {"sole", "pop", "stretch", "skate", "body"})) return false;
  constexpr Bound kNonNegative = {true, 0, false, false, 0, false};
  const struct {
    const char *name;
    mfp_fixed Bounds::*member;
  } fields[] = {{"sole", &Bounds::sole}, {"pop", &Bounds::pop}, {"skate", &Bounds::skate}, {"body", &Bounds::body}};
  for (const auto &f : fields)
    if (const json *x = find(v, f.name))
      if (!fixed(*x, key_path(path, f.name), kNonNegative, &(out->*f.member))) return false;
  if (const json *x = find(v, "stretch"))
    if (!int32(*x, key_path(path, "stretch"), 0, INT32_MAX, &out->stretch)) return false;
  return true;
}

bool Loader::segment(const json &v, const std::string &path, const std::vector<CharacterSpec> &chars, Segment *out) {
  if (!object(v, path, {"name", "character", "from", "to", "expect_fk", "bounds"})) return false;
  out->character = 0;
  if (const json *c = find(v, "character")) {
    const std::string cp = key_path(path, "character");
    if (c->is_string()) {
      const std::string name = c->get<std::string>();
      int64_t found = -1;
      for (size_t i = 0; i < chars.size() && found < 0; ++i)
        if (chars[i].name == name) found = (int64_t)i;
      if (found < 0) return reject(cp, "no character is named \"" + name + "\"");
      out->character = (int32_t)found;
    } else {
      if (!c->is_number()) return reject(cp, "must be a character index or name");
      int64_t i = 0;
      if (!integer(*c, cp, INT32_MIN, INT32_MAX, &i)) return false;
      if (i < 0 || i >= (int64_t)chars.size())
        return reject(cp, "character " + std::to_string(i) + " out of range (" + std::to_string(chars.size()) +
                            " characters: 0.." + std::to_string(chars.size() - 1) + ")");
      out->character = (int32_t)i;
    }
  }
  out->name = chars[(size_t)out->character].name;
  if (const json *n = find(v, "name"))
    if (!text(*n, key_path(path, "name"), &out->name)) return false;
  int64_t from = 0, to = frames_;
  if (const json *f = find(v, "from"))
    if (!seconds_to_frame(*f, key_path(path, "from"), &from)) return false;
  if (const json *t = find(v, "to"))
    if (!seconds_to_frame(*t, key_path(path, "to"), &to)) return false;
  if (to > frames_)
    return reject(key_path(path, "to"), "frame " + std::to_string(to) + " is after the end of the run (" +
                                          std::to_string(frames_) + " frames)");
  if (from > to) return reject(path, "\"from\" is after \"to\" (frames " + std::to_string(from) + " > " +
                                       std::to_string(to) + ")");
  if (from == to) return reject(path, "empty: \"from\" and \"to\" are the same frame (" + std::to_string(from) + ")");
  out->first_frame = (int32_t)from;
  out->end_frame = (int32_t)to;
  if (const json *e = find(v, "expect_fk")) {
    int32_t f = 0;
    if (!flag(*e, key_path(path, "expect_fk"), &f)) return false;
    out->expect_fk = f != 0;
  }
  if (const json *b = find(v, "bounds"))
    if (!bounds(*b, key_path(path, "bounds"), &out->bounds)) return false;
  return true;
}

bool Loader::load(const json &doc, Scenario *s) {
  const std::string root = "$";
  if (!object(doc, root,
              {"name", "description", "dt", "duration", "frames", "ground", "characters", "segments", "outputs",
               "bounds"}))
    return false;
  if (const json *x = find(doc, "name"))
    if (!text(*x, key_path(root, "name"), &s->name)) return false;
  if (const json *x = find(doc, "description")) {
    std::string ignored;
    if (!text(*x, key_path(root, "description"), &ignored)) return false;
  }
  if (const json *x = find(doc, "dt"))
    if (!fixed(*x, key_path(root, "dt"), kDt, &s->dt)) return false;
  dt_ = s->dt;

  const json *duration = find(doc, "duration"), *frames = find(doc, "frames");
  if (duration && frames) return reject(root, "give either \"duration\" or \"frames\", not both");
  if (!duration && !frames) return reject(key_path(root, "duration"), "required value missing (or \"frames\")");
  int64_t n = 0;
  if (duration) {
    const std::string p = key_path(root, "duration");
    double d = 0;
    if (!number(*duration, p, &d)) return false;
    if (!(d > 0)) return reject(p, "must be > 0 (got " + number_text(d) + ")");
    if (!seconds_to_frame(*duration, p, &n)) return false;
    if (n < 1) return reject(p, "shorter than one step of dt");
    if (n > kMaxFrames)
      return reject(p, "is " + std::to_string(n) + " frames, more than " + std::to_string(kMaxFrames));
  } else if (!integer(*frames, key_path(root, "frames"), 1, kMaxFrames, &n)) {
    return false;
  }
  frames_ = n;
  s->frames = (int32_t)n;

  if (const json *g = find(doc, "ground")) {
    const std::string gp = key_path(root, "ground");
    if (!array(*g, gp, 0, kMaxShapes)) return false;
    for (size_t i = 0; i < g->size(); ++i) {
      Shape shape_out;
      if (!shape((*g)[i], index_path(gp, i), &shape_out)) return false;
      s->ground.push_back(std::move(shape_out));
    }
  }

  const json *chars = find(doc, "characters");
  const std::string cp = key_path(root, "characters");
  if (!chars) return reject(cp, "required value missing");
  if (!array(*chars, cp, 1, kMaxCharacters)) return false;
  for (size_t i = 0; i < chars->size(); ++i)
    if (!character((*chars)[i], index_path(cp, i), &s->characters)) return false;

  if (const json *o = find(doc, "outputs")) {
    const std::string op = key_path(root, "outputs");
    if (!object(*o, op, {"svg", "csv", "record"})) return false;
    if (const json *x = find(*o, "svg"))
      if (!text(*x, key_path(op, "svg"), &s->outputs.svg)) return false;
    if (const json *x = find(*o, "csv"))
      if (!text(*x, key_path(op, "csv"), &s->outputs.csv)) return false;
    if (const json *x = find(*o, "record"))
      if (!text(*x, key_path(op, "record"), &s->outputs.record)) return false;
  }

  if (const json *b = find(doc, "bounds"))
    if (!bounds(*b, key_path(root, "bounds"), &s->bounds)) return false;
  if (const json *segs = find(doc, "segments")) {
    const std::string sp = key_path(root, "segments");
    if (!array(*segs, sp, 0, kMaxSegments)) return false;
    for (size_t i = 0; i < segs->size(); ++i) {
      Segment seg;
      seg.bounds = s->bounds;
      if (!segment((*segs)[i], index_path(sp, i), s->characters, &seg)) return false;
      s->segments.push_back(std::move(seg));
    }
  }
  return true;
}

void set_error(std::string *error, const std::string &message) {
  if (error) *error = message;
}

}  // namespace

bool load_scenario_json(const std::string &text, Scenario *out, std::string *error) {
  if (!out) {
    set_error(error, "load_scenario_json: no output scenario");
    return false;
  }
  SyntaxCheck check(text);
  if (!json::sax_parse(text, &check, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true)) {
    set_error(error, check.error().empty() ? "invalid JSON" : check.error());
    return false;
  }
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
  if (doc.is_discarded()) {
    set_error(error, "invalid JSON");
    return false;
  }
  Scenario s;
  Loader loader;
  if (!loader.load(doc, &s)) {
    set_error(error, loader.error());
    return false;
  }
  *out = std::move(s);
  return true;
}

bool load_scenario_file(const char *path, Scenario *out, std::string *error) {
  if (!path) {
    set_error(error, "load_scenario_file: no path");
    return false;
  }
  FILE *f = fopen(path, "rb");
  if (!f) {
    set_error(error, std::string("cannot open: ") + strerror(errno));
    return false;
  }
  std::string text;
  char buf[65536];
  size_t got;
  bool too_big = false;
  while ((got = fread(buf, 1, sizeof buf, f)) > 0) {
    if ((long)(text.size() + got) > kMaxFileBytes) {
      too_big = true;
      break;
    }
    text.append(buf, got);
  }
  const bool read_error = ferror(f) != 0;
  const int read_errno = errno;
  fclose(f);
  if (too_big) {
    set_error(error, "larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB");
    return false;
  }
  if (read_error) {
    set_error(error, std::string("cannot read: ") + strerror(read_errno));
    return false;
  }
  Scenario s;
  if (!load_scenario_json(text, &s, error)) return false;
  if (s.name.empty()) {
    std::string base = path;
    const size_t slash = base.find_last_of('/');
    if (slash != std::string::npos) base = base.substr(slash + 1);
    if (base.size() > 5 && base.compare(base.size() - 5, 5, ".json") == 0) base.resize(base.size() - 5);
    s.name = base;
  }
  *out = std::move(s);
  return true;
}

}  // namespace sim
