// SPDX-License-Identifier: MIT
// `import pdem`: the kernel's System with NumPy arrays, and the driver's
// run, sweep, resonance search and reference models as functions that
// return dictionaries (the JSON documents of docs/output.md, with each
// list of points also given as NumPy columns). docs/library.md is the
// user's page.
//
// Arrays: pdem keeps the grains in cell-sorted structure-of-arrays slots, so
// an (N, 3) array in id order is always a new array, filled in place by
// the System's whole-array calls (one copy, no temporary). Inputs are read
// where they lie when they are C-contiguous float64, else converted once.
// The heavy calls release the GIL; a System is for one thread at a time.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "check.hpp"
#include "collision.hpp"
#include "commands.hpp"
#include "measurement.hpp"
#include "model_device.hpp"
#include "model_output.hpp"
#include "output.hpp"
#include "pdem/system.hpp"
#include "resonance_run.hpp"
#include "scene.hpp"
#include "scene_files.hpp"
#include "sweep.hpp"
#include "trace.hpp"
#include "zero_restitution.hpp"

namespace py = pybind11;
using pdem::damper::Scene;

// An input array of reals: float64, C-contiguous, converted once where it is
// not. A complex array (or list of complex numbers) is refused with a
// TypeError: NumPy's cast to float would drop the imaginary parts with only
// a ComplexWarning.
struct Input : py::array_t<double, py::array::c_style | py::array::forcecast> {
  using array_t::array_t;
  Input() = default;
  explicit Input(array_t&& a) : array_t(std::move(a)) {}
};

namespace pybind11::detail {
template <>
struct type_caster<Input> {
  PYBIND11_TYPE_CASTER(Input, const_name("numpy.ndarray[numpy.float64]"));
  bool load(handle source, bool convert) {
    if (!convert && !Input::array_t::check_(source)) return false;
    if (const py::array given = py::array::ensure(source); given && given.dtype().kind() == 'c')
      throw py::type_error("pdem takes real arrays (float64), not complex ones (dtype " +
                           py::str(given.dtype()).cast<std::string>() + "): pass .real if that is what is meant");
    auto converted = Input::array_t::ensure(source);
    if (!converted) return false;
    value = Input(std::move(converted));
    return true;
  }
  static handle cast(const Input& source, return_value_policy, handle) { return source.inc_ref(); }
};
}  // namespace pybind11::detail

namespace {

// An input array of `rows` x `columns` (columns 1: a vector of rows), read in place.
std::span<const double> rows_of(const Input& a, std::size_t rows, std::size_t columns, const char* name) {
  if (columns > 1 && a.ndim() != 2)
    throw py::value_error(std::string(name) + " must be an (N, " + std::to_string(columns) + ") array (got " +
                          std::to_string(a.ndim()) + " dimensions)");
  const bool shaped = columns == 1 ? (a.ndim() == 1 && static_cast<std::size_t>(a.shape(0)) == rows)
                                   : (a.ndim() == 2 && static_cast<std::size_t>(a.shape(0)) == rows &&
                                      static_cast<std::size_t>(a.shape(1)) == columns);
  if (!shaped) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(rows) +
                          (columns == 1 ? ",)" : ", " + std::to_string(columns) + ")") + " (got " + shape + ")");
  }
  return {a.data(), rows * columns};
}

py::array_t<double> new_rows(std::size_t rows, std::size_t columns) {
  if (columns == 1) return py::array_t<double>({static_cast<py::ssize_t>(rows)});
  return py::array_t<double>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
}

std::span<double> span_of(py::array_t<double>& a) { return {a.mutable_data(), static_cast<std::size_t>(a.size())}; }

pdem::Vec3<double> vec3(const std::vector<double>& v, const char* name) {
  if (v.size() != 3) throw py::value_error(std::string(name) + " must have 3 components (got " + std::to_string(v.size()) + ")");
  return {v[0], v[1], v[2]};
}

// JSON to Python: objects to dicts, arrays to lists, numbers to float or int.
py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

// A list of point objects as columns: each key whose value is a number (or
// null, NaN in the column) in every point, as a float64 array.
py::dict columns_of(const nlohmann::json& points) {
  py::dict columns;
  if (!points.is_array() || points.empty()) return columns;
  for (auto it = points.front().begin(); it != points.front().end(); ++it) {
    const std::string& key = it.key();
    bool numeric = true;
    for (const auto& p : points)
      numeric = numeric && p.contains(key) && (p.at(key).is_number() || p.at(key).is_null());
    if (!numeric) continue;
    py::array_t<double> column({static_cast<py::ssize_t>(points.size())});
    double* out = column.mutable_data();
    for (std::size_t k = 0; k < points.size(); ++k)
      out[k] = points[k].at(key).is_null() ? std::nan("") : points[k].at(key).get<double>();
    columns[py::str(key)] = column;
  }
  return columns;
}

// As the CLI's --threads: 0 (all cores) to 4096; more, or a negative count, would reach OpenMP unchecked.
void check_threads(int threads) {
  if (threads < 0 || threads > 4096)
    throw py::value_error("threads must be an integer in [0, 4096], 0 for all cores (got " + std::to_string(threads) +
                          ")");
}

// Where scenes named without a path are found: the folders pdem/__init__.py
// sets (the package's, the install prefix's), then the source tree's.
std::vector<std::filesystem::path> scene_folders{PDEM_SOURCE_SCENES};

std::string scene_file(const std::string& name) { return pdem::damper::find_scene(name, scene_folders); }

Scene scene_of(const std::optional<std::string>& path, const std::vector<std::string>& overrides) {
  Scene scene = path ? pdem::damper::load_scene(scene_file(*path)) : Scene{};
  for (const std::string& assignment : overrides) pdem::damper::apply_override(scene, assignment);
  return scene;
}

// What every result names, as the CLI's meta (commands.hpp): a result saved as
// JSON is then one pdem check and pdem merge take.
nlohmann::json meta_of(const std::optional<std::string>& path, const std::vector<std::string>& overrides,
                       const Scene& scene) {
  return pdem::damper::result_meta(path ? scene_file(*path) : std::string(), overrides, scene);
}

py::dict with_columns(const nlohmann::json& document, const char* points_key = "points") {
  py::dict d = to_python(document).cast<py::dict>();
  if (document.contains(points_key)) d["columns"] = columns_of(document.at(points_key));
  return d;
}

// A setting's value as T, or a TypeError that names the setting and the type it got: pybind11's own
// cast_error reaches Python as a bare RuntimeError ("Unable to cast ..."). A flag must be a bool (ledger=2
// is refused, as by the C interface), a number anything float() takes but a string.
template <class T>
T setting(const py::handle& value, const std::string& name, const char* expected) {
  const auto got = [&] { return py::str(py::type::of(value).attr("__name__")).cast<std::string>(); };
  const bool is_bool = py::isinstance<py::bool_>(value) || got() == "bool_";  // NumPy's bool_ too
  if constexpr (std::is_same_v<T, bool>) {
    if (!is_bool) throw py::type_error(name + " must be " + expected + " (got " + got() + ")");
  } else if constexpr (std::is_arithmetic_v<T>) {
    // True is an int to Python, not a count or a number here.
    if (is_bool || py::isinstance<py::str>(value))
      throw py::type_error(name + " must be " + expected + " (got " + got() + ")");
  } else if constexpr (!std::is_same_v<T, std::string>) {
    if (py::isinstance<py::str>(value)) throw py::type_error(name + " must be " + expected + " (got str)");
  }
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    // An int that C++ cannot hold (threads=2**40, gravity=10**400) is a value out of range.
    if constexpr (std::is_arithmetic_v<T>)
      if (py::isinstance<py::int_>(value))
        throw py::value_error(name + " is out of range (got " + py::str(value).cast<std::string>().substr(0, 40) + ")");
    throw py::type_error(name + " must be " + expected + " (got " + got() + ")");
  }
}

pdem::SystemConfig system_config(const py::object& walls, const py::object& periodic, const py::dict& contact,
                                 const py::kwargs& settings) {
  pdem::SystemConfig c;
  if (!walls.is_none()) {
    c.walls.clear();
    for (const py::handle w : walls) {
      const py::dict d = w.cast<py::dict>();
      pdem::WallPlane plane;
      if (!d.contains("normal") || !d.contains("point"))
        throw py::value_error("a wall needs its normal and a point of its plane (and may have velocity and name)");
      for (const auto& item : d) {
        const std::string key = item.first.cast<std::string>();
        if (key == "normal") plane.normal = vec3(setting<std::vector<double>>(item.second, "a wall's normal", "3 numbers"), "a wall's normal");
        else if (key == "point") plane.point = vec3(setting<std::vector<double>>(item.second, "a wall's point", "3 numbers"), "a wall's point");
        else if (key == "velocity") plane.velocity = vec3(setting<std::vector<double>>(item.second, "a wall's velocity", "3 numbers"), "a wall's velocity");
        else if (key == "name") plane.name = setting<std::string>(item.second, "a wall's name", "a string");
        else throw py::value_error("a wall's keys are normal, point, velocity and name (got '" + key + "')");
      }
      c.walls.push_back(plane);
    }
  }
  if (!periodic.is_none()) {
    for (const auto& item : periodic.cast<py::dict>()) {
      const std::string axis = item.first.cast<std::string>();
      const int k = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
      if (k < 0) throw py::value_error("periodic's keys are 'x', 'y' and 'z' (got '" + axis + "')");
      const auto range = setting<std::pair<double, double>>(item.second, "periodic['" + axis + "']", "a pair (lo, hi) of numbers");
      c.periodic[k] = {range.first, range.second};
    }
  }
  for (const auto& item : contact) {
    const std::string key = item.first.cast<std::string>();
    if (key == "kn") c.contact.kn = setting<double>(item.second, "contact kn", "a number");
    else if (key == "gamma_n") c.contact.gamma_n = setting<double>(item.second, "contact gamma_n", "a number");
    else if (key == "gamma_t") c.contact.gamma_t = setting<double>(item.second, "contact gamma_t", "a number");
    else if (key == "mu") c.contact.mu = setting<double>(item.second, "contact mu", "a number");
    else if (key == "clamp") c.contact.clamp = setting<bool>(item.second, "contact clamp", "True or False");
    else if (key == "onset_correction") c.contact.onset_correction = setting<bool>(item.second, "contact onset_correction", "True or False");
    else if (key == "torque_arm") {
      const std::string arm = setting<std::string>(item.second, "contact torque_arm", "a string");
      if (arm == "radius") c.contact.torque_arm = pdem::TorqueArm::radius;
      else if (arm == "contact_point") c.contact.torque_arm = pdem::TorqueArm::contact_point;
      else throw py::value_error("contact torque_arm must be 'radius' or 'contact_point' (got '" + arm + "')");
    } else {
      throw py::value_error("contact's keys are kn, gamma_n, gamma_t, mu, clamp, torque_arm and onset_correction (got '" +
                            key + "')");
    }
  }
  for (const auto& item : settings) {
    const std::string key = item.first.cast<std::string>();
    if (key == "gravity") c.gravity = setting<double>(item.second, "gravity", "a number");
    else if (key == "skin_fraction") c.skin_fraction = setting<double>(item.second, "skin_fraction", "a number");
    else if (key == "max_overlap_fraction") c.max_overlap_fraction = setting<double>(item.second, "max_overlap_fraction", "a number");
    else if (key == "max_impact_speed") c.max_impact_speed = setting<double>(item.second, "max_impact_speed", "a number");
    else if (key == "ledger") c.ledger = setting<bool>(item.second, "ledger", "True or False");
    else if (key == "specialize") c.specialize = setting<bool>(item.second, "specialize", "True or False");
    else if (key == "threads") c.threads = setting<int>(item.second, "threads", "an integer");
    else if (key == "instruction_set") {
      const std::string set = setting<std::string>(item.second, "instruction_set", "a string");
      if (set == "automatic") c.instruction_set = pdem::InstructionSet::automatic;
      else if (set == "scalar") c.instruction_set = pdem::InstructionSet::scalar;
      else if (set == "avx2") c.instruction_set = pdem::InstructionSet::avx2;
      else if (set == "avx512") c.instruction_set = pdem::InstructionSet::avx512;
      else throw py::value_error("instruction_set must be 'automatic', 'scalar', 'avx2' or 'avx512' (got '" + set + "')");
    } else {
      throw py::type_error("System() got an unexpected setting '" + key +
                           "'; the settings are walls, periodic, contact, gravity, skin_fraction, "
                           "max_overlap_fraction, max_impact_speed, ledger, specialize, threads, instruction_set");
    }
  }
  return c;
}

py::list box_walls(double length_x, double length_y, double height) {
  py::list walls;
  for (const pdem::WallPlane& w : pdem::box_walls({length_x, length_y, height})) {
    py::dict d;
    d["normal"] = py::make_tuple(w.normal.x, w.normal.y, w.normal.z);
    d["point"] = py::make_tuple(w.point.x, w.point.y, w.point.z);
    d["velocity"] = py::make_tuple(w.velocity.x, w.velocity.y, w.velocity.z);
    d["name"] = w.name;
    walls.append(d);
  }
  return walls;
}

// Array getters and setters of the System, as (N, 3) or (N,) arrays (the
// forces and torques' getters evaluate them where stale, hence not const).
template <auto Get, class System>
py::array_t<double> get_rows(System& s, std::size_t columns) {
  py::array_t<double> a = new_rows(s.size(), columns);
  (s.*Get)(span_of(a));
  return a;
}

template <void (pdem::System::*Set)(std::span<const double>)>
void set_rows(pdem::System& s, const Input& values, std::size_t columns, const char* name) {
  const std::span<const double> data = rows_of(values, s.size(), columns, name);
  py::gil_scoped_release release;
  (s.*Set)(data);
}

py::dict ledger_dict(const pdem::EnergyLedger& e) {
  py::dict d;
  d["kinetic_translational"] = e.kinetic_translational, d["kinetic_rotational"] = e.kinetic_rotational;
  d["gravitational"] = e.gravitational, d["contact_elastic"] = e.contact_elastic;
  d["collision_grain"] = e.collision_grain, d["collision_wall"] = e.collision_wall;
  d["friction_grain"] = e.friction_grain, d["friction_wall"] = e.friction_wall;
  d["wall_work"] = e.wall_work, d["baseline_stored"] = e.baseline_stored;
  d["stored"] = e.stored(), d["dissipated"] = e.dissipated(), d["residual"] = e.residual();
  return d;
}

}  // namespace

PYBIND11_MODULE(_pdem, m) {
  m.doc() = "pdem: a discrete element kernel for granular dampers, and the paper's damper (docs/library.md)";
  m.attr("__version__") = PDEM_VERSION;

  m.def(
      "_set_scene_folders",
      [](const std::vector<std::string>& folders) {
        scene_folders.assign(folders.begin(), folders.end());
        scene_folders.emplace_back(PDEM_SOURCE_SCENES);
      },
      "Where scenes named without a path are found (pdem/__init__.py sets it).");
  m.def("_scene_names", [] { return pdem::damper::scene_names(scene_folders); });

  // pdem::Error by kind, and the driver's SceneError, as Python exceptions.
  static py::exception<pdem::Error> unstable(m, "UnstableError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pdem::Error& e) {
      if (e.kind() == pdem::ErrorKind::invalid_argument) PyErr_SetString(PyExc_ValueError, e.what());
      else if (e.kind() == pdem::ErrorKind::out_of_memory) PyErr_SetString(PyExc_MemoryError, e.what());
      else unstable(e.what());
    } catch (const pdem::damper::SceneError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def("box_walls", &box_walls, py::arg("length_x"), py::arg("length_y"), py::arg("height"),
        "The six walls of a box [0, length_x] x [0, length_y] x [0, height], as System(walls=...) takes them.");

  py::class_<pdem::System>(m, "System", "Spheres between walls, stepped by velocity Verlet with an energy ledger.")
      .def(py::init([](const py::object& walls, const py::object& periodic, const py::dict& contact,
                       const py::kwargs& settings) {
             return new pdem::System(system_config(walls, periodic, contact, settings));
           }),
           py::arg("walls") = py::none(), py::arg("periodic") = py::none(), py::arg("contact") = py::dict(),
           "walls: a list of {normal, point, velocity, name} (default: the damper's box); periodic: {'x': (low, "
           "length), ...}; contact: {kn, gamma_n, gamma_t, mu, clamp, torque_arm, onset_correction}; and gravity, "
           "skin_fraction, max_overlap_fraction, max_impact_speed, ledger, specialize, threads, instruction_set.")
      .def(
          "add_particles",
          [](pdem::System& s, const Input& positions, const Input& radii, const Input& masses,
             const std::optional<Input>& velocities, const std::optional<Input>& angular_velocities,
             const std::optional<Input>& inertias) {
            const std::size_t n = positions.ndim() == 2 ? static_cast<std::size_t>(positions.shape(0)) : 0;
            const auto x = rows_of(positions, n, 3, "positions");
            const auto r = rows_of(radii, n, 1, "radii");
            const auto mass = rows_of(masses, n, 1, "masses");
            std::span<const double> v, w, inertia;
            if (velocities) v = rows_of(*velocities, n, 3, "velocities");
            if (angular_velocities) w = rows_of(*angular_velocities, n, 3, "angular_velocities");
            if (inertias) inertia = rows_of(*inertias, n, 1, "inertias");
            std::vector<pdem::ParticleState> states(n);
            for (std::size_t k = 0; k < n; ++k) {
              states[k].position = {x[3 * k], x[3 * k + 1], x[3 * k + 2]};
              if (!v.empty()) states[k].velocity = {v[3 * k], v[3 * k + 1], v[3 * k + 2]};
              if (!w.empty()) states[k].angular_velocity = {w[3 * k], w[3 * k + 1], w[3 * k + 2]};
              states[k].radius = r[k], states[k].mass = mass[k];
              states[k].inertia = inertia.empty() ? 0.0 : inertia[k];
            }
            return s.add_particles(states);
          },
          py::arg("positions"), py::arg("radii"), py::arg("masses"), py::arg("velocities") = py::none(),
          py::arg("angular_velocities") = py::none(), py::arg("inertias") = py::none(),
          "Adds grains, all or none; returns the first one's id. positions (N, 3), radii and masses (N,).")
      .def("__len__", &pdem::System::size)
      .def_property(
          "positions", [](const pdem::System& s) { return get_rows<&pdem::System::get_positions>(s, 3); },
          [](pdem::System& s, const Input& a) { set_rows<&pdem::System::set_positions>(s, a, 3, "positions"); },
          "(N, 3), m, in id order. Setting keeps the neighbour list while the grains stay within half the skin.")
      .def_property(
          "velocities", [](const pdem::System& s) { return get_rows<&pdem::System::get_velocities>(s, 3); },
          [](pdem::System& s, const Input& a) { set_rows<&pdem::System::set_velocities>(s, a, 3, "velocities"); },
          "(N, 3), m/s")
      .def_property(
          "angular_velocities",
          [](const pdem::System& s) { return get_rows<&pdem::System::get_angular_velocities>(s, 3); },
          [](pdem::System& s, const Input& a) {
            set_rows<&pdem::System::set_angular_velocities>(s, a, 3, "angular_velocities");
          },
          "(N, 3), rad/s")
      .def_property(
          "radii", [](const pdem::System& s) { return get_rows<&pdem::System::get_radii>(s, 1); },
          [](pdem::System& s, const Input& a) { set_rows<&pdem::System::set_radii>(s, a, 1, "radii"); }, "(N,), m")
      .def_property_readonly(
          "masses", [](const pdem::System& s) { return get_rows<&pdem::System::get_masses>(s, 1); }, "(N,), kg")
      .def_property_readonly(
          "inertias", [](const pdem::System& s) { return get_rows<&pdem::System::get_inertias>(s, 1); },
          "(N,), kg m^2")
      .def(
          "set_masses",
          [](pdem::System& s, const Input& masses, const std::optional<Input>& inertias) {
            const auto m = rows_of(masses, s.size(), 1, "masses");
            const auto i = inertias ? rows_of(*inertias, s.size(), 1, "inertias") : std::span<const double>();
            s.set_masses(m, i);
          },
          py::arg("masses"), py::arg("inertias") = py::none(), "Masses (and inertias; default: solid spheres).")
      .def(
          "forces", [](pdem::System& s) { return get_rows<&pdem::System::get_forces>(s, 3); },
          "Contact forces at the current state, (N, 3), N (evaluated if the state changed).")
      .def(
          "torques", [](pdem::System& s) { return get_rows<&pdem::System::get_torques>(s, 3); },
          "Contact torques, (N, 3), N m.")
      .def(
          "dissipation_rates",
          [](pdem::System& s) {
            std::vector<pdem::GrainDissipation> rates(s.size());
            s.get_dissipation_rates(rates);
            py::dict d;
            const char* names[4] = {"collision_grain", "friction_grain", "collision_wall", "friction_wall"};
            double pdem::GrainDissipation::*fields[4] = {
                &pdem::GrainDissipation::collision_grain, &pdem::GrainDissipation::friction_grain,
                &pdem::GrainDissipation::collision_wall, &pdem::GrainDissipation::friction_wall};
            for (int c = 0; c < 4; ++c) {
              py::array_t<double> a = new_rows(s.size(), 1);
              for (std::size_t k = 0; k < rates.size(); ++k) a.mutable_data()[k] = rates[k].*fields[c];
              d[names[c]] = a;
            }
            return d;
          },
          "Each grain's share of the dissipation rates by ledger account, W: a dict of (N,) arrays.")
      .def(
          "contacts",
          [](pdem::System& s) {
            const std::vector<pdem::Contact> contacts = s.contacts();
            const std::size_t n = contacts.size();
            py::array_t<std::int32_t> particle({static_cast<py::ssize_t>(n)}), other({static_cast<py::ssize_t>(n)}),
                wall({static_cast<py::ssize_t>(n)});
            py::array_t<double> overlap = new_rows(n, 1), normal = new_rows(n, 3), normal_force = new_rows(n, 1),
                                tangential = new_rows(n, 3), collision = new_rows(n, 1), friction = new_rows(n, 1);
            for (std::size_t k = 0; k < n; ++k) {
              const pdem::Contact& c = contacts[k];
              particle.mutable_data()[k] = c.particle, other.mutable_data()[k] = c.other, wall.mutable_data()[k] = c.wall;
              overlap.mutable_data()[k] = c.overlap, normal_force.mutable_data()[k] = c.normal_force;
              collision.mutable_data()[k] = c.collision_power, friction.mutable_data()[k] = c.friction_power;
              const double nv[3] = {c.normal.x, c.normal.y, c.normal.z};
              const double tv[3] = {c.tangential_force.x, c.tangential_force.y, c.tangential_force.z};
              for (int i = 0; i < 3; ++i) normal.mutable_data()[3 * k + i] = nv[i], tangential.mutable_data()[3 * k + i] = tv[i];
            }
            py::dict d;
            d["particle"] = particle, d["other"] = other, d["wall"] = wall, d["overlap"] = overlap;
            d["normal"] = normal, d["normal_force"] = normal_force, d["tangential_force"] = tangential;
            d["collision_power"] = collision, d["friction_power"] = friction;
            return d;
          },
          "The contacts at the latest force evaluation, each pair once: a dict of arrays (other = -1: a wall).")
      .def("evaluate_forces", &pdem::System::evaluate_forces, py::call_guard<py::gil_scoped_release>())
      .def(
          "set_wall_frame",
          [](pdem::System& s, const std::vector<double>& displacement, const std::vector<double>& velocity) {
            s.set_wall_frame({vec3(displacement, "displacement"), vec3(velocity, "velocity")});
          },
          py::arg("displacement"), py::arg("velocity"))
      .def(
          "step",
          [](pdem::System& s, double dt, const std::optional<std::vector<double>>& displacement,
             const std::optional<std::vector<double>>& velocity) {
            if (displacement.has_value() != velocity.has_value())
              throw py::value_error("step: give both displacement and velocity of the frame's end, or neither");
            pdem::WallFrame end{s.wall_frame().displacement + dt * s.wall_frame().velocity, s.wall_frame().velocity};
            if (displacement) end = {vec3(*displacement, "displacement"), vec3(*velocity, "velocity")};
            py::gil_scoped_release release;
            s.step(dt, end);
          },
          py::arg("dt"), py::arg("displacement") = py::none(), py::arg("velocity") = py::none(),
          "One step of dt; the walls' frame ends at (displacement, velocity), else moves on at its velocity.")
      .def(
          "run",
          [](pdem::System& s, double dt, std::int64_t steps) {
            if (steps < 0) throw py::value_error("steps must be >= 0 (got " + std::to_string(steps) + ")");
            py::gil_scoped_release release;
            for (std::int64_t k = 0; k < steps; ++k) s.step(dt);
          },
          py::arg("dt"), py::arg("steps"), "steps steps of dt, the walls' frame moving on at its velocity.")
      .def("ledger", [](pdem::System& s) { return ledger_dict(s.ledger()); }, "The energy ledger, J, as a dict.")
      .def("reset_ledger", &pdem::System::reset_ledger)
      .def(
          "wall_loads",
          [](pdem::System& s) {
            const auto loads = s.wall_loads();
            py::array_t<double> force = new_rows(loads.size(), 3), power = new_rows(loads.size(), 1),
                                onset = new_rows(loads.size(), 3);
            for (std::size_t w = 0; w < loads.size(); ++w) {
              const double f[3] = {loads[w].force.x, loads[w].force.y, loads[w].force.z};
              const double j[3] = {loads[w].onset_impulse.x, loads[w].onset_impulse.y, loads[w].onset_impulse.z};
              for (int i = 0; i < 3; ++i) force.mutable_data()[3 * w + i] = f[i], onset.mutable_data()[3 * w + i] = j[i];
              power.mutable_data()[w] = loads[w].power;
            }
            py::dict d;
            d["force"] = force, d["power"] = power, d["onset_impulse"] = onset;
            return d;
          },
          "What the grains exert on each wall: force (W, 3), power (W,), onset_impulse (W, 3).")
      .def_property_readonly("time", &pdem::System::time)
      .def_property_readonly("steps", &pdem::System::steps)
      .def("max_time_step", &pdem::System::max_time_step, "The largest dt a step accepts, s.")
      .def_property_readonly("neighbor_list_builds", &pdem::System::neighbor_list_builds);

  m.def(
      "run",
      [](const std::optional<std::string>& scene_path, std::optional<double> frequency,
         const std::vector<std::string>& overrides) {
        const Scene scene = scene_of(scene_path, overrides);
        const double f = frequency ? *frequency : scene.drive.frequency;
        if (!(f > 0.0 && f <= 10000.0)) throw py::value_error("frequency must be in (0, 10000] Hz (got " + std::to_string(f) + ")");
        pdem::damper::check_point_budget(scene, f);
        nlohmann::json document;
        {
          py::gil_scoped_release release;
          const pdem::damper::SweepPoint point{{}, pdem::damper::run_point(scene, f), 0, {}};
          document = {{"meta", meta_of(scene_path, overrides, scene)}, {"point", pdem::damper::point_json(point)}};
        }
        return to_python(document);
      },
      py::arg("scene") = py::none(), py::arg("frequency") = py::none(), py::arg("overrides") = std::vector<std::string>{},
      "One drive frequency run to its stationary state (pdem run): {'meta', 'point'}.");

  m.def(
      "sweep",
      [](const std::optional<std::string>& scene_path, const std::vector<double>& frequencies,
         const std::vector<std::string>& grid, const std::vector<std::string>& zip,
         const std::vector<std::string>& overrides, int threads, bool continued) {
        check_threads(threads);
        const Scene scene = scene_of(scene_path, overrides);
        std::vector<pdem::damper::GridAxis> grid_axes, zip_axes;
        for (const auto& g : grid) grid_axes.push_back(pdem::damper::parse_grid(g, "grid"));
        for (const auto& z : zip) zip_axes.push_back(pdem::damper::parse_grid(z, "zip"));
        if (frequencies.empty()) throw py::value_error("sweep needs at least one frequency");
        for (const double f : frequencies)
          if (!(f > 0.0 && f <= 10000.0)) throw py::value_error("frequencies must be in (0, 10000] Hz (got " + std::to_string(f) + ")");
        const auto cases = pdem::damper::sweep_cases(scene, grid_axes, zip_axes);
        for (const auto& c : cases)
          for (const double f : frequencies) pdem::damper::check_point_budget(c.scene, f);
        nlohmann::json document;
        {
          py::gil_scoped_release release;
          const auto points = pdem::damper::run_sweep(
              cases, frequencies, threads, {}, {},
              continued ? pdem::damper::DriveStart::continued : pdem::damper::DriveStart::settled);
          nlohmann::json list = nlohmann::json::array();
          for (const auto& p : points) list.push_back(pdem::damper::point_json(p));
          nlohmann::json meta = meta_of(scene_path, overrides, scene);
          meta["sweep"] = pdem::damper::sweep_meta(frequencies, grid_axes, zip_axes, cases);
          meta["sweep"]["continued"] = continued;
          document = {{"meta", meta}, {"points", list}};
        }
        return with_columns(document);
      },
      py::arg("scene") = py::none(), py::arg("frequencies"), py::arg("grid") = std::vector<std::string>{},
      py::arg("zip") = std::vector<std::string>{}, py::arg("overrides") = std::vector<std::string>{},
      py::arg("threads") = 0, py::arg("continued") = false,
      "Frequencies times the cases of grid and zip axes ('section.key=v1,v2'), as pdem sweep: "
      "{'meta', 'points', 'columns'}; a failed point has its 'error'.");

  m.def(
      "resonance",
      [](const std::optional<std::string>& scene_path, const std::vector<std::string>& overrides,
         const std::string& model, std::optional<std::pair<double, double>> range, double tolerance, int grid_points,
         std::optional<double> clearance, int threads) {
        check_threads(threads);
        const Scene scene = scene_of(scene_path, overrides);
        pdem::damper::ResonanceOptions options;
        if (model == "dem") options.model = pdem::damper::ResponseModel::dem;
        else if (model == "zero-restitution") options.model = pdem::damper::ResponseModel::zero_restitution;
        else throw py::value_error("model must be 'dem' or 'zero-restitution' (got '" + model + "')");
        if (range) {
          if (!(range->first > 0.0 && range->second > range->first && range->second <= 10000.0))
            throw py::value_error("range must be (a, b) with 0 < a < b <= 10000 Hz");
          options.f_low = range->first, options.f_high = range->second;
        }
        options.tolerance = tolerance, options.grid_points = grid_points, options.clearance = clearance;
        options.threads = threads;
        pdem::damper::check_resonance_options(options);
        nlohmann::json document;
        {
          py::gil_scoped_release release;
          document = pdem::damper::resonance_json(pdem::damper::scene_resonance(scene, options));
          document["meta"] = meta_of(scene_path, overrides, scene);
          document["meta"]["model"] = model;
        }
        return with_columns(document);
      },
      py::arg("scene") = py::none(), py::arg("overrides") = std::vector<std::string>{}, py::arg("model") = "dem",
      py::arg("range") = py::none(), py::arg("tolerance") = 0.02, py::arg("grid_points") = 0,
      py::arg("clearance") = py::none(), py::arg("threads") = 0,
      "f_r and z_r, the peak of the stationary response (pdem resonance): a dict with 'points' and their 'columns'.");

  m.def(
      "model",
      [](const std::string& name, const std::vector<double>& frequencies, const std::optional<std::string>& scene_path,
         const std::vector<std::string>& overrides, std::optional<double> clearance, std::int64_t cycles,
         std::int64_t transient) {
        const Scene s = scene_of(scene_path, overrides);
        for (const double f : frequencies)
          if (!(f > 0.0 && f <= 10000.0)) throw py::value_error("frequencies must be in (0, 10000] Hz (got " + std::to_string(f) + ")");
        nlohmann::json document{{"meta", meta_of(scene_path, overrides, s)}};
        document["meta"]["model"] = name;
        nlohmann::json rows = nlohmann::json::array();
        if (name == "sdof") {
          const nlohmann::json sdof = pdem::damper::sdof_json(s, frequencies);
          rows = sdof.at("points");
          document["natural_frequency_empty"] = sdof.at("natural_frequency_empty");
          document["natural_frequency_mass_corrected"] = sdof.at("natural_frequency_mass_corrected");
        } else if (name == "zero-restitution") {
          if (cycles < 1 || cycles > 10000000) throw py::value_error("cycles must be in [1, 10000000]");
          if (transient < 0 || transient > 10000000) throw py::value_error("transient must be in [0, 10000000] (0: automatic)");
          py::gil_scoped_release release;
          const pdem::damper::ModelDevice device = pdem::damper::model_device(s, clearance);
          pdem::damper::ZeroRestitutionSettings settings;
          settings.measured_cycles = cycles, settings.transient_cycles = transient;
          for (const double f : frequencies)
            rows.push_back(pdem::damper::model_point_json(pdem::damper::solve_zero_restitution(device.device, f, settings)));
          document["meta"]["clearance"] = device.device.clearance;
          document["meta"]["clearance_source"] = device.clearance_source;
          document["meta"]["particle_mass"] = device.device.particle_mass;
        } else {
          throw py::value_error("model must be 'sdof' or 'zero-restitution' (got '" + name + "')");
        }
        document["points"] = rows;
        return with_columns(document);
      },
      py::arg("name"), py::arg("frequencies"), py::arg("scene") = py::none(),
      py::arg("overrides") = std::vector<std::string>{}, py::arg("clearance") = py::none(), py::arg("cycles") = 1000,
      py::arg("transient") = 0,
      "A reference model (pdem model): 'sdof' (the empty and the mass-corrected enclosure, exact) or "
      "'zero-restitution' (one plastic mass in the clearance): {'meta', 'points', 'columns'}.");
  m.def(
      "collide",
      [](const std::optional<std::string>& scene_path, const std::vector<std::string>& overrides, double v0,
         std::optional<double> vt, std::optional<double> angle, double w1, double w2, bool wall,
         double steps_per_contact, double start_phase) {
        const Scene scene = scene_of(scene_path, overrides);
        // The ranges of pdem collide's options.
        auto require = [](const char* name, double v, double low, double high, bool low_open, bool high_open) {
          const bool ok = std::isfinite(v) && (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
          if (!ok) {
            std::ostringstream text;
            text << name << " must be finite and in " << (low_open ? "(" : "[") << low << ", " << high
                 << (high_open ? ")" : "]") << " (got " << v << ")";
            throw py::value_error(text.str());
          }
        };
        require("v0", v0, 0.0, 1000.0, true, false);
        if (vt && angle) throw py::value_error("give vt or angle, not both");
        if (vt) require("vt", *vt, -1000.0, 1000.0, false, false);
        if (angle) require("angle", *angle, 0.0, 90.0, false, true);
        require("w1", w1, -1e6, 1e6, false, false);
        require("w2", w2, -1e6, 1e6, false, false);
        require("steps_per_contact", steps_per_contact, 10.0, 1e5, false, false);
        require("start_phase", start_phase, 0.0, 1.0, false, true);
        pdem::damper::CollisionSetup setup;
        setup.wall = wall, setup.spin_1 = w1, setup.spin_2 = w2;
        setup.steps_per_contact = steps_per_contact, setup.start_phase = start_phase;
        setup.normal_speed = angle ? v0 * std::cos(*angle * std::numbers::pi / 180.0) : v0;
        setup.tangential_speed = angle ? v0 * std::sin(*angle * std::numbers::pi / 180.0) : vt.value_or(0.0);
        nlohmann::json document;
        {
          py::gil_scoped_release release;
          document = pdem::damper::collision_json(pdem::damper::run_collision(scene, setup));
        }
        return to_python(document);
      },
      py::arg("scene") = py::none(), py::arg("overrides") = std::vector<std::string>{}, py::arg("v0") = 1.0,
      py::arg("vt") = py::none(), py::arg("angle") = py::none(), py::arg("w1") = 0.0, py::arg("w2") = 0.0,
      py::arg("wall") = false, py::arg("steps_per_contact") = 10000.0, py::arg("start_phase") = 0.0,
      "One two-body collision without gravity (pdem collide): two of the scene's grains, or one on the fixed "
      "floor (wall=True), meeting at v0 (with angle, degrees from the normal, v0 is the impact speed): "
      "{'e_n', 'e_t', 'E_coll', 'E_fric', ...}.");

  m.def(
      "trace",
      [](const std::optional<std::string>& scene_path, double frequency, const std::vector<std::string>& overrides,
         int cycles) {
        const Scene scene = scene_of(scene_path, overrides);
        if (!(frequency > 0.0 && frequency <= 10000.0))
          throw py::value_error("frequency must be in (0, 10000] Hz (got " + std::to_string(frequency) + ")");
        if (cycles < 1 || cycles > 1000)
          throw py::value_error("cycles must be in [1, 1000] (got " + std::to_string(cycles) + ")");
        pdem::damper::check_point_budget(scene, frequency);
        nlohmann::json document;
        {
          py::gil_scoped_release release;
          document = pdem::damper::trace_json(pdem::damper::record_trace(scene, frequency, cycles));
          document["meta"] = meta_of(scene_path, overrides, scene);
        }
        py::dict d = to_python(document).cast<py::dict>();
        py::dict samples;  // the columns as float64 arrays
        for (auto it = document.at("samples").begin(); it != document.at("samples").end(); ++it)
          samples[py::str(it.key())] = py::array_t<double>(py::cast(it.value().get<std::vector<double>>()));
        d["samples"] = samples;
        return d;
      },
      py::arg("scene") = py::none(), py::arg("frequency"), py::arg("overrides") = std::vector<std::string>{},
      py::arg("cycles") = 3,
      "The damper's stationary motion at one frequency (pdem trace): {'meta', 'f', 'converged', "
      "'transient_cycles', 'samples'}, the samples (t, base, floor, ceiling, grain_top, grain_bottom, "
      "grain_centre_of_mass) as NumPy arrays.");

  m.def(
      "check",
      [](const std::string& reference, const std::vector<std::int64_t>& points, int threads) {
        check_threads(threads);
        pdem::damper::CheckOptions options;
        options.reference = reference, options.threads = threads;
        for (const std::int64_t k : points) {
          if (k < 0) throw py::value_error("points are indices from 0 (got " + std::to_string(k) + ")");
          options.points.push_back(static_cast<std::size_t>(k));
        }
        nlohmann::json document;
        {
          py::gil_scoped_release release;
          document = pdem::damper::check_json(pdem::damper::check_reference(options));
        }
        py::dict d = to_python(document).cast<py::dict>();
        d["passed"] = document.at("failed").get<std::size_t>() == 0;
        return d;
      },
      py::arg("reference"), py::arg("points") = std::vector<std::int64_t>{}, py::arg("threads") = 0,
      "The energy-balance regression check (pdem check): reruns a run.json or sweep.json's points (all, or "
      "those named) and compares every field: {'reference', 'checks', 'failed', 'passed'}.");
}
