// SPDX-License-Identifier: MIT
#include "scene.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <functional>
#include <limits>
#include <sstream>
#include <toml++/toml.h>

namespace pdem::damper {
namespace {

constexpr std::uintmax_t max_scene_bytes = 1 << 20;  // a scene is a few hundred bytes
// The finest run.accuracy: the collision's error at t_c / 1000, the finest step
// the search tries, is about 7e-6 for the paper's grains.
constexpr double min_accuracy = 1e-5;

enum class ValueType { real, integer, boolean, choice, real_or_auto };

struct KeyDefinition {
  std::string name;  // "section.key"
  std::string unit;  // docs/scene.md's unit in short ASCII form; "-" for a pure number, a count, a flag or a choice
  ValueType type;
  double low, high;  // allowed range (real, integer)
  bool low_open;
  std::vector<std::string> choices;  // for choice
  std::function<void(Scene&, double)> set_number;
  std::function<void(Scene&, const std::string&)> set_text;
  std::string range() const {
    std::ostringstream s;
    switch (type) {
      case ValueType::boolean: return "true or false";
      case ValueType::choice: {
        for (std::size_t i = 0; i < choices.size(); ++i) s << (i ? " or " : "") << '"' << choices[i] << '"';
        return s.str();
      }
      default: break;
    }
    if (type == ValueType::real_or_auto) s << "\"auto\" or a number in ";
    else if (type == ValueType::integer) s << "an integer in ";
    else s << "a number in ";
    s << (low_open ? "(" : "[") << low << ", ";
    if (std::isinf(high)) s << "inf)"; else s << high << "]";
    if (unit != "-") s << " " << unit;
    return s.str();
  }
};

KeyDefinition real(std::string name, std::string unit, double low, double high, bool low_open,
                   std::function<void(Scene&, double)> set) {
  return {std::move(name), std::move(unit), ValueType::real, low, high, low_open, {}, std::move(set), {}};
}
KeyDefinition integer(std::string name, std::string unit, double low, double high,
                      std::function<void(Scene&, double)> set) {
  return {std::move(name), std::move(unit), ValueType::integer, low, high, false, {}, std::move(set), {}};
}
KeyDefinition boolean(std::string name, std::string unit, std::function<void(Scene&, double)> set) {
  return {std::move(name), std::move(unit), ValueType::boolean, 0, 1, false, {}, std::move(set), {}};
}
KeyDefinition choice(std::string name, std::string unit, std::vector<std::string> choices,
                     std::function<void(Scene&, const std::string&)> set) {
  return {std::move(name), std::move(unit), ValueType::choice, 0, 0, false, std::move(choices), {}, std::move(set)};
}

const std::vector<KeyDefinition>& definitions() {
  static const std::vector<KeyDefinition> keys = {
      integer("grains.count", "-", 0, 10000000, [](Scene& s, double v) { s.grains.count = static_cast<std::int64_t>(v); }),
      real("grains.diameter", "m", 1e-6, 1, false, [](Scene& s, double v) { s.grains.diameter = v; }),
      real("grains.mass", "kg", 0, 1e3, true, [](Scene& s, double v) { s.grains.mass = v; }),
      real("grains.density", "kg/m^3", 0, 1e5, true, [](Scene& s, double v) { s.grains.density = v; }),
      real("grains.total_mass", "kg", 0, 1e6, true, [](Scene& s, double v) { s.grains.total_mass = v; }),
      integer("grains.seed", "-", 0, 9007199254740991.0, [](Scene& s, double v) { s.grains.seed = static_cast<std::int64_t>(v); }),
      real("contact.kn", "N m^-3/2", 0, 1e15, true, [](Scene& s, double v) { s.contact.kn = v; }),
      real("contact.young", "Pa", 0, 1e15, true, [](Scene& s, double v) { s.contact.young = v; }),
      real("contact.poisson", "-", -1, 0.5, true, [](Scene& s, double v) { s.contact.poisson = v; }),
      choice("contact.kn_scaling", "-", {"hertz", "fixed"},
             [](Scene& s, const std::string& v) { s.contact.kn_scaling = v; }),
      real("contact.gamma_n", "kg m^-1/2 s^-1", 0, 1e12, false, [](Scene& s, double v) { s.contact.gamma_n = v; }),
      real("contact.gamma_t", "kg m^-1/2 s^-1", 0, 1e12, false, [](Scene& s, double v) { s.contact.gamma_t = v; }),
      real("contact.mu", "-", 0, 100, false, [](Scene& s, double v) { s.contact.mu = v; }),
      boolean("contact.clamp", "-", [](Scene& s, double v) { s.contact.clamp = v != 0; }),
      boolean("contact.onset_correction", "-", [](Scene& s, double v) { s.contact.onset_correction = v != 0; }),
      choice("contact.torque_arm", "-", {"radius", "contact_point"},
             [](Scene& s, const std::string& v) {
               s.contact.torque_arm = v == "radius" ? TorqueArm::radius : TorqueArm::contact_point;
             }),
      real("enclosure.mass", "kg", 0, 1e6, true, [](Scene& s, double v) { s.enclosure.mass = v; }),
      real("enclosure.side", "m", 0, 100, true, [](Scene& s, double v) { s.enclosure.side = v; }),
      real("enclosure.height", "m", 0, 100, true, [](Scene& s, double v) { s.enclosure.height = v; }),
      real("enclosure.spring", "N/m", 0, 1e12, true, [](Scene& s, double v) { s.enclosure.spring = v; }),
      real("enclosure.dashpot", "N s/m", 0, 1e9, false, [](Scene& s, double v) { s.enclosure.dashpot = v; }),
      choice("drive.mode", "-", {"spring", "prescribed"}, [](Scene& s, const std::string& v) { s.drive.mode = v; }),
      real("drive.amplitude", "m", 0, 10, false, [](Scene& s, double v) { s.drive.amplitude = v; }),
      real("drive.frequency", "Hz", 0, 10000, true, [](Scene& s, double v) { s.drive.frequency = v; }),
      real("world.gravity", "m/s^2", 0, 1000, false, [](Scene& s, double v) { s.world.gravity = v; }),
      {"run.dt", "s", ValueType::real_or_auto, 0, 1, true, {}, [](Scene& s, double v) { s.run.dt = v; }, {}},
      real("run.accuracy", "-", 0, 0.1, false, [](Scene& s, double v) { s.run.accuracy = v; }),
      real("run.settle_energy", "J/grain", 0, 1e6, true, [](Scene& s, double v) { s.run.settle_energy = v; }),
      real("run.settle_max_time", "s", 0, 1e5, true, [](Scene& s, double v) { s.run.settle_max_time = v; }),
      real("run.tolerance", "-", 0, 1, true, [](Scene& s, double v) { s.run.tolerance = v; }),
      integer("run.block_cycles", "cycles", 1, 100000, [](Scene& s, double v) { s.run.block_cycles = static_cast<std::int64_t>(v); }),
      integer("run.max_cycles", "cycles", 1, 10000000, [](Scene& s, double v) { s.run.max_cycles = static_cast<std::int64_t>(v); }),
      integer("run.max_steps", "steps", 1, 1e15, [](Scene& s, double v) { s.run.max_steps = static_cast<std::int64_t>(v); }),
      real("run.max_wall_time", "s", 0, 1e9, false, [](Scene& s, double v) { s.run.max_wall_time = v; }),
      boolean("run.ledger", "-", [](Scene& s, double v) { s.run.ledger = v != 0; }),
      integer("run.threads", "-", 0, 4096, [](Scene& s, double v) { s.run.threads = static_cast<std::int64_t>(v); }),
      choice("run.instruction_set", "-", {"automatic", "scalar", "avx2", "avx512"},
             [](Scene& s, const std::string& v) { s.run.instruction_set = v; }),
      choice("run.start", "-", {"zero-restitution", "linear"}, [](Scene& s, const std::string& v) { s.run.start = v; }),
  };
  return keys;
}

// At most 64 characters of text a user gave, for messages: a message echoes
// what was wrong, not megabytes of it.
std::string excerpt(const std::string& text) { return text.size() <= 64 ? text : text.substr(0, 61) + "..."; }

// Control characters shown as \xNN, so that a message stays on one line.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (static_cast<unsigned char>(c) >= 0x20) {
      out += c;
      continue;
    }
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(c));
    out += escaped;
  }
  return out;
}

const KeyDefinition& find_key(const std::string& name) {
  for (const auto& k : definitions())
    if (k.name == name) return k;
  std::ostringstream s;
  s << "unknown scene key '" << excerpt(name) << "'; known keys:";
  for (const auto& k : definitions()) s << ' ' << k.name;
  throw SceneError(s.str());
}

// The shortest text that reads back as v.
std::string shortest(double v) {
  char buffer[32];
  return {buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr};
}

// As shortest, but always reads as a float: 250.0, not 250.
std::string shortest_float(double v) {
  std::string text = shortest(v);
  if (std::isfinite(v) && text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

[[noreturn]] void wrong_value(const KeyDefinition& key, const std::string& got) {
  throw SceneError("scene key " + key.name + " must be " + key.range() + " (got " + got + ")");
}

void check_number(const KeyDefinition& key, double v, const std::string& text) {
  const bool ok = std::isfinite(v) && (key.low_open ? v > key.low : v >= key.low) && v <= key.high;
  if (!ok) wrong_value(key, text);
}

std::string describe(const toml::node& node) {
  std::ostringstream s;
  if (node.is_string()) s << '"' << excerpt(*node.value<std::string>()) << '"';
  else if (node.is_table()) s << "a table";
  else if (node.is_array()) s << "an array";
  else if (node.is_boolean()) s << (*node.value<bool>() ? "true" : "false");
  else if (node.is_integer()) s << *node.value<std::int64_t>();
  else if (node.is_floating_point()) s << *node.value<double>();
  else s << "a date or time";
  return s.str();
}

void apply_node(Scene& scene, const KeyDefinition& key, const toml::node& node) {
  const std::string text = describe(node);
  switch (key.type) {
    case ValueType::real:
    case ValueType::real_or_auto:
      if (key.type == ValueType::real_or_auto && node.is_string() && *node.value<std::string>() == "auto") {
        key.set_number(scene, 0.0);
        return;
      }
      if (!node.is_integer() && !node.is_floating_point()) wrong_value(key, text);
      check_number(key, *node.value<double>(), text);
      key.set_number(scene, *node.value<double>());
      return;
    case ValueType::integer:
      // 250.0 is a TOML float: say so, since describe() prints it as 250.
      if (node.is_floating_point())
        throw SceneError("scene key " + key.name + " must be " + key.range() +
                         ", written without a decimal point or exponent (got the floating-point number " +
                         shortest_float(*node.value<double>()) + ")");
      if (!node.is_integer()) wrong_value(key, text);
      check_number(key, static_cast<double>(*node.value<std::int64_t>()), text);
      key.set_number(scene, static_cast<double>(*node.value<std::int64_t>()));
      return;
    case ValueType::boolean:
      if (!node.is_boolean()) wrong_value(key, text);
      key.set_number(scene, *node.value<bool>() ? 1.0 : 0.0);
      return;
    case ValueType::choice: {
      if (!node.is_string()) wrong_value(key, text);
      const std::string v = *node.value<std::string>();
      for (const auto& c : key.choices)
        if (c == v) {
          key.set_text(scene, v);
          return;
        }
      wrong_value(key, text);
    }
  }
}

// grains.total_mass decides the grains only where there are grains to share it.
bool shares_total_mass(const Scene& s) { return s.grains.total_mass > 0.0 && s.grains.count > 0; }

double sphere_volume(double diameter) { return std::numbers::pi / 6.0 * diameter * diameter * diameter; }

// Mutually exclusive keys and derived constraints, checked once all keys are read.
void check_consistency(const Scene& s, bool mass_set, bool density_set, bool kn_set, bool young_set) {
  if (mass_set && density_set) throw SceneError("scene keys grains.mass and grains.density are exclusive: set one");
  if (kn_set && young_set) throw SceneError("scene keys contact.kn and contact.young are exclusive: set one");
  if (s.run.dt > 0.0 && s.run.accuracy > 0.0)
    throw SceneError("scene keys run.dt and run.accuracy are exclusive: give the time step or the accuracy it must reach");
  if (s.run.accuracy > 0.0 && s.run.accuracy < min_accuracy) {
    std::ostringstream message;
    message << "scene key run.accuracy must be 0 (off) or in [" << min_accuracy << ", 0.1] (got " << s.run.accuracy
            << "): a finer accuracy needs a step below t_c / 1000";
    throw SceneError(message.str());
  }
  const double d = s.grain_diameter();
  if (shares_total_mass(s) && !(d >= 1e-6)) {
    std::ostringstream message;
    message << "scene keys grains.total_mass = " << s.grains.total_mass << " kg and grains.count = " << s.grains.count
            << " give grains of diameter " << d << " m; at least 1e-06 m (grains.diameter's range)";
    throw SceneError(message.str());
  }
  if (d < s.enclosure.side && d < s.enclosure.height) return;
  if (!shares_total_mass(s))
    throw SceneError("scene key grains.diameter must be smaller than enclosure.side and enclosure.height");
  std::ostringstream message;
  message << "scene keys grains.total_mass = " << s.grains.total_mass << " kg and grains.count = " << s.grains.count
          << " give grains of diameter " << d << " m (density " << s.grain_density()
          << " kg/m^3), which must be smaller than enclosure.side and enclosure.height";
  throw SceneError(message.str());
}

struct Presence {
  bool mass = false, density = false, kn = false, young = false;
  void note(const std::string& name) {
    if (name == "grains.mass") mass = true;
    if (name == "grains.density") density = true;
    if (name == "contact.kn") kn = true;
    if (name == "contact.young") young = true;
  }
};

}  // namespace

double Scene::grain_mass() const {
  if (shares_total_mass(*this)) return grains.total_mass / static_cast<double>(grains.count);
  if (grains.density > 0.0) return grains.density * sphere_volume(grains.diameter);
  return grains.mass;
}

double Scene::grain_density() const {
  return grains.density > 0.0 ? grains.density : grains.mass / sphere_volume(grains.diameter);
}

double Scene::grain_diameter() const {
  if (!shares_total_mass(*this)) return grains.diameter;
  return std::cbrt(6.0 / std::numbers::pi * grain_mass() / grain_density());
}

double Scene::hertz_stiffness() const {
  // "fixed" evaluates the law at the reference diameter, where sqrt(d / d) is exactly 1.
  const double d = contact.kn_scaling == "fixed" ? grains.diameter : grain_diameter();
  if (contact.young > 0.0)
    return contact.young * std::sqrt(0.5 * d) / (3.0 * (1.0 - contact.poisson * contact.poisson));
  return contact.kn * std::sqrt(d / grains.diameter);
}

std::string Scene::stiffness_rule() const {
  const bool fixed = contact.kn_scaling == "fixed";
  const std::string d = fixed ? shortest(grains.diameter) : "d";
  if (contact.young > 0.0)
    return contact.kn_scaling + ": k_n = " + shortest(contact.young) + " * sqrt(" + d + " / 2) / (3 (1 - " +
           shortest(contact.poisson) + "^2))";
  if (fixed) return "fixed: k_n = " + shortest(contact.kn);
  return "hertz: k_n = " + shortest(contact.kn) + " * sqrt(d / " + shortest(grains.diameter) + ")";
}

SystemConfig Scene::system_config() const {
  SystemConfig c;
  c.walls = pdem::box_wall_list({enclosure.side, enclosure.side, enclosure.height});
  c.contact.kn = hertz_stiffness();
  c.contact.gamma_n = contact.gamma_n;
  c.contact.gamma_t = contact.gamma_t;
  c.contact.mu = contact.mu;
  c.contact.clamp = contact.clamp;
  c.contact.onset_correction = contact.onset_correction;
  c.contact.torque_arm = contact.torque_arm;
  c.gravity = world.gravity;
  c.ledger = run.ledger;
  c.threads = run.kernel_threads;
  const std::string& set = run.instruction_set;
  c.instruction_set = set == "scalar"   ? InstructionSet::scalar
                      : set == "avx2"   ? InstructionSet::avx2
                      : set == "avx512" ? InstructionSet::avx512
                                        : InstructionSet::automatic;
  return c;
}

Scene load_scene(const std::string& path) {
  // A scene is a regular file of text: a folder, a device (/dev/zero) or a
  // FIFO (which would block for good) is refused before it is opened.
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::is_regular_file(status))
    throw SceneError("scene file " + excerpt(path) + ": " +
                     (error                                   ? error.message()
                      : std::filesystem::is_directory(status) ? std::string("a directory, not a regular file")
                                                              : std::string("not a regular file")));
  if (std::filesystem::file_size(path, error) > max_scene_bytes || error)
    throw SceneError("scene file " + excerpt(path) + ": larger than 1 MiB, or unreadable");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw SceneError("scene file " + excerpt(path) + ": cannot be read");
  return parse_scene(text.str(), path);
}

// Whether TOML text holds a '#' outside its strings ("..." with \ escapes, '...' literal).
bool has_comment(const std::string& text) {
  char quote = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quote == '"' && c == '\\') ++k;
    else if (quote != 0 && c == quote) quote = 0;
    else if (quote == 0 && (c == '"' || c == '\'')) quote = c;
    else if (quote == 0 && c == '#') return true;
  }
  return false;
}

void apply_override(Scene& scene, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set expects section.key=value (got '" + excerpt(assignment) + "')");
  const std::string name = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const KeyDefinition& definition = find_key(name);
  // The value is read as TOML: a newline would start another key, and a '#' outside a string a comment that
  // swallows the rest; either would run with something other than what was typed.
  const bool control = std::any_of(value.begin(), value.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 && c != '\t';  // a tab is TOML whitespace
  });
  if (control || has_comment(value))
    throw SceneError("scene key " + name + ": the value must be one TOML value, without a line break, control character "
                     "or '#' comment (got '" + printable(excerpt(value)) + "')");
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + value);
  } catch (const toml::parse_error&) {
    // A bare word is taken as a string, so --set drive.mode=prescribed works unquoted.
    parsed = toml::table{{"value", value}};
  }
  apply_node(scene, definition, *parsed.get("value"));
  // An override of one of two exclusive keys replaces the other.
  if (name == "grains.mass") scene.grains.density = 0.0;
  if (name == "contact.kn") scene.contact.young = 0.0;
  if (name == "run.dt" && scene.run.dt > 0.0) scene.run.accuracy = 0.0;
  if (name == "run.accuracy" && scene.run.accuracy > 0.0) scene.run.dt = 0.0;
  check_consistency(scene, false, false, false, false);
}

std::string scene_key_unit(const std::string& key) { return find_key(key).unit; }

std::vector<std::string> scene_keys() {
  std::vector<std::string> out;
  for (const auto& k : definitions()) out.push_back(k.name + ": " + k.range());
  return out;
}

// load_scene's rules on text already in memory (the fuzz target's entry):
// the same parse, key loop and checks; source_name stands for the path in
// the messages. Throws SceneError.
Scene parse_scene(std::string_view text, const std::string& source_name) {
  toml::table table;
  try {
    table = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << "scene file " << excerpt(source_name) << ": " << e.description() << " (line " << e.source().begin.line << ")";
    throw SceneError(s.str());
  }
  Scene scene;
  Presence presence;
  for (auto&& [section, content] : table) {
    const std::string section_name(section.str());
    const toml::table* entries = content.as_table();
    if (entries == nullptr)
      throw SceneError("scene file " + excerpt(source_name) + ": '" + excerpt(section_name) +
                       "' must be a section ([grains], [contact], [enclosure], [drive], [world], [run])");
    for (auto&& [key, value] : *entries) {
      const std::string name = section_name + "." + std::string(key.str());
      const KeyDefinition& definition = find_key(name);
      apply_node(scene, definition, value);
      presence.note(name);
    }
  }
  check_consistency(scene, presence.mass, presence.density, presence.kn, presence.young);
  return scene;
}

}  // namespace pdem::damper
