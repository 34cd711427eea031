// SPDX-License-Identifier: MIT
#include "check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <omp.h>

#include "damper.hpp"
#include "output.hpp"
#include "parallel_for.hpp"

namespace pdem::damper {
namespace {

// The order the sections are applied in: the enclosure before the grains, so
// that no intermediate scene refuses a grain larger than the default box.
constexpr const char* section_order[] = {"enclosure", "world", "drive", "run", "contact", "grains"};

// Keys whose resolved value 0 means "not set" (their range excludes 0).
bool unset(const std::string& key, const nlohmann::json& value) {
  return (key == "grains.density" || key == "grains.total_mass" || key == "contact.young") && value.is_number() &&
         value.get<double>() == 0.0;
}

std::string value_text(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

nlohmann::json read_reference(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw SceneError("pdem check: " + path + " is not a regular file");
  if (std::filesystem::file_size(path, error) > (std::uintmax_t{1} << 30) || error)
    throw SceneError("pdem check: " + path + " is larger than 1 GiB, or unreadable");
  std::ifstream in(path);
  nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
  if (document.is_discarded() || !document.is_object() || !document.contains("meta") || !document.contains("points"))
    throw SceneError("pdem check: " + path + " is not a pdem run or sweep result (JSON with meta and points)");
  // Fields change meaning between schema versions: a reference of another one is compared with nothing.
  const nlohmann::json& version = document.at("meta").contains("schema_version")
                                      ? document.at("meta").at("schema_version")
                                      : nlohmann::json();
  if (!version.is_number_integer() || version.get<std::int64_t>() != output_schema_version)
    throw SceneError("pdem check: " + path + ": meta.schema_version must be " +
                     std::to_string(output_schema_version) + ", this pdem's outputs' (got " +
                     version.dump().substr(0, 64) + ")");
  return document;
}

// The case keys of sweep point k (none for a run).
std::vector<std::pair<std::string, std::string>> case_keys(const nlohmann::json& meta, std::size_t k) {
  std::vector<std::pair<std::string, std::string>> keys;
  if (!meta.contains("sweep")) return keys;
  const nlohmann::json& sweep = meta.at("sweep");
  if (sweep.value("continued", false))
    throw SceneError("pdem check: a continued sweep (pdem sweep --continue) cannot be checked point by point: each "
                     "point starts where the one before ended; rerun the sweep itself and compare");
  const std::size_t frequencies = sweep.at("frequencies").size();
  if (frequencies == 0 || k / frequencies >= sweep.at("cases").size())
    throw SceneError("pdem check: point index " + std::to_string(k) + " lies outside meta.sweep's cases");
  const std::size_t c = k / frequencies;
  for (const auto& pair : sweep.at("cases").at(c).at("keys")) keys.emplace_back(pair.at(0), pair.at(1));
  return keys;
}

// Three combined uncertainties of a difference of two independent results.
double three_sigma(double a, double b) { return 3.0 * std::hypot(a, b); }

}  // namespace

Scene scene_of_result(const nlohmann::json& meta) {
  if (meta.contains("state"))
    throw SceneError("pdem check: the result started from the state file " + meta.at("state").dump() +
                     ", which the result does not hold: only runs from the scene's own grains can be rerun");
  if (!meta.contains("scene_resolved") || !meta.at("scene_resolved").is_object())
    throw SceneError("pdem check: the result has no meta.scene_resolved");
  const nlohmann::json& resolved = meta.at("scene_resolved");
  Scene scene;
  for (const char* section : section_order) {
    // A missing section would be rerun at the defaults (250 grains for a result of 20) and reported as a failure.
    if (!resolved.contains(section) || !resolved.at(section).is_object())
      throw SceneError(std::string("pdem check: the result's meta.scene_resolved has no [") + section +
                       "] section: not a complete pdem result");
    // An override of grains.mass (contact.kn) clears grains.density
    // (contact.young): the first of each pair goes first.
    std::vector<std::pair<std::string, nlohmann::json>> keys;
    for (const auto& item : resolved.at(section).items()) keys.emplace_back(item.key(), item.value());
    std::stable_partition(keys.begin(), keys.end(), [](const auto& k) { return k.first == "mass" || k.first == "kn"; });
    for (const auto& [key, value] : keys) {
      const std::string name = std::string(section) + "." + key;
      if (!unset(name, value)) apply_override(scene, name + "=" + value_text(value));
    }
  }
  // A result written before contact.onset_correction existed ran plain
  // velocity Verlet: rerun it so.
  if (resolved.contains("contact") && !resolved.at("contact").contains("onset_correction"))
    scene.contact.onset_correction = false;
  return scene;
}

std::vector<FieldCheck> compare_points(std::size_t index, const PointResult& reference, const PointResult& rerun,
                                       double tolerance) {
  std::vector<FieldCheck> checks;
  auto add = [&](const std::string& field, double a, double b, double allowed) {
    checks.push_back({index, field, a, b, allowed, std::abs(b - a) <= allowed});
  };
  // Each field's allowed difference: three standard errors of the
  // difference, from each point's correlation-corrected standard error and
  // the transient it reports left in its mean. The reference's part is
  // capped at the larger of the rerun's own and half the scene's tolerance
  // of the value, so that a reference cannot widen the check.
  auto compare = [&](const std::string& field, double PointResult::*value, double PointResult::*sem, double left) {
    const double own = std::hypot(rerun.*sem, left);
    const double cap = std::max(own, 0.5 * tolerance * std::abs(rerun.*value));
    const double claimed = std::hypot(reference.*sem, left);
    const double theirs = std::isfinite(claimed) ? std::min(claimed, cap) : cap;
    add(field, reference.*value, rerun.*value, three_sigma(theirs, own) + 1e-12 * std::abs(rerun.*value));
  };
  compare("z_amp", &PointResult::z_amp, &PointResult::z_amp_sem, std::abs(rerun.z_amp_transient));
  // The energies' transients: the grains' dissipation's, in proportion.
  const double energy_left = rerun.E_grains != 0.0 ? std::abs(rerun.E_grains_transient / rerun.E_grains) : 0.0;
  auto energy = [&](const std::string& field, double PointResult::*e, double PointResult::*sem) {
    compare(field, e, sem, energy_left * std::abs(rerun.*e));
  };
  energy("E_coll", &PointResult::E_coll, &PointResult::E_coll_sem);
  energy("E_fric", &PointResult::E_fric, &PointResult::E_fric_sem);
  energy("E_coll_wall", &PointResult::E_coll_wall, &PointResult::E_coll_wall_sem);
  energy("E_fric_wall", &PointResult::E_fric_wall, &PointResult::E_fric_wall_sem);
  energy("E_dashpot", &PointResult::E_dashpot, &PointResult::E_dashpot_sem);
  energy("W_base", &PointResult::W_base, &PointResult::W_base_sem);
  energy("W_grains", &PointResult::W_grains, &PointResult::W_grains_sem);
  // The ledger must close no worse than it did (the rerun's residual at most twice the reference's, or
  // 1e-9 of the base's work), and the reference's residual must be one a rerun can bear out (at most 100
  // times the rerun's, or 1e-6): a reference claiming 1e300 would otherwise let any residual pass, while a
  // rerun that closes better, on another processor, still does.
  const double a = std::abs(reference.ledger_residual_ratio), b = std::abs(rerun.ledger_residual_ratio);
  const double closure = std::max(2.0 * a, 1e-9);
  const bool plausible = a <= std::max(100.0 * b, 1e-6);
  checks.push_back({index, "|ledger_residual_ratio|", a, b, closure,
                    std::isfinite(a) && std::isfinite(b) && b <= closure && plausible});
  add("f", reference.f, rerun.f, 0.0);
  add("dt", reference.dt, rerun.dt, 1e-12 * reference.dt);
  add("converged", reference.converged, rerun.converged, 0.0);
  return checks;
}

CheckReport check_reference(const CheckOptions& options) {
  const nlohmann::json document = read_reference(options.reference);
  const nlohmann::json& meta = document.at("meta");
  std::vector<SweepPoint> references;
  std::vector<const SweepPoint*> chosen;
  std::vector<Scene> scenes;
  // Whatever of the reference is missing or mistyped is bad input (exit 2).
  try {
    const Scene base = scene_of_result(meta);
    for (const auto& j : document.at("points")) {
      try {
        references.push_back(point_from_json(j));
      } catch (const SceneError& e) {
        throw SceneError("pdem check: " + options.reference + ": " + e.what());
      }
    }
    // A reference is one run's points, each once; repeated ones would only be rerun again.
    std::vector<std::size_t> indices;
    for (const SweepPoint& p : references) indices.push_back(p.index);
    std::sort(indices.begin(), indices.end());
    if (const auto twice = std::adjacent_find(indices.begin(), indices.end()); twice != indices.end())
      throw SceneError("pdem check: " + options.reference + " holds point " + std::to_string(*twice) +
                       " more than once: not one run's result");
    // A point that failed in the reference has no result to compare with.
    if (options.points.empty()) {
      for (const SweepPoint& p : references)
        if (p.error.empty()) chosen.push_back(&p);
        else std::fprintf(stderr, "pdem check: point %zu failed in the reference and is not rerun\n", p.index);
      if (chosen.empty()) throw SceneError("pdem check: every point of " + options.reference + " failed: nothing to compare");
    } else {
      for (std::size_t i = 0; i < options.points.size(); ++i) {
        const std::size_t k = options.points[i];
        if (std::find(options.points.begin(), options.points.begin() + i, k) != options.points.begin() + i)
          throw SceneError("--points: point " + std::to_string(k) + " is named more than once");
        const SweepPoint* found = nullptr;
        for (const SweepPoint& p : references) found = p.index == k ? &p : found;
        if (found == nullptr) throw SceneError("--points: the reference has no point " + std::to_string(k));
        if (!found->error.empty())
          throw SceneError("--points: point " + std::to_string(k) + " failed in the reference: nothing to compare");
        chosen.push_back(found);
      }
    }
    for (const SweepPoint* p : chosen) {
      Scene scene = base;
      for (const auto& [key, value] : case_keys(meta, p->index)) apply_override(scene, key + "=" + value);
      check_point_budget(scene, p->result.f);
      scenes.push_back(scene);
    }
  } catch (const nlohmann::json::exception& e) {
    throw SceneError("pdem check: " + options.reference + ": a field is missing or of the wrong type (" +
                     std::string(e.what()) + ")");
  }
  std::fprintf(stderr, "pdem check: rerunning %zu point%s of %s\n", chosen.size(), chosen.size() == 1 ? "" : "s",
               options.reference.c_str());
  std::vector<PointResult> reruns(chosen.size());
  omp_set_num_threads(worker_threads(options.threads));
  parallel_for(chosen.size(), [&](std::size_t k) { reruns[k] = run_point(scenes[k], chosen[k]->result.f); });

  std::vector<FieldCheck> checks;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const auto point = compare_points(chosen[k]->index, chosen[k]->result, reruns[k], scenes[k].run.tolerance);
    checks.insert(checks.end(), point.begin(), point.end());
  }
  std::size_t failed = 0;
  for (const FieldCheck& c : checks) failed += c.passed ? 0 : 1;
  return {options.reference, chosen.size(), checks, failed};
}

nlohmann::json check_json(const CheckReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const FieldCheck& c : report.checks)
    rows.push_back({{"point", c.point},
                    {"field", c.field},
                    {"reference", c.reference},
                    {"rerun", c.rerun},
                    {"tolerance", c.tolerance},
                    {"passed", c.passed}});
  return {{"reference", report.reference}, {"checks", rows}, {"failed", report.failed}};
}

int check_command(const CheckOptions& options) {
  const CheckReport report = check_reference(options);
  if (options.json) {
    std::cout << check_json(report).dump(2) << "\n";
  } else {
    std::printf("%6s %-24s %16s %16s %12s %12s  %s\n", "point", "field", "reference", "rerun", "|difference|",
                "tolerance", "verdict");
    for (const FieldCheck& c : report.checks)
      std::printf("%6zu %-24s %16.9g %16.9g %12.3g %12.3g  %s\n", c.point, c.field.c_str(), c.reference, c.rerun,
                  std::abs(c.rerun - c.reference), c.tolerance, c.passed ? "ok" : "FAIL");
    std::printf("%zu of %zu fields agree over %zu point%s; %s\n", report.checks.size() - report.failed,
                report.checks.size(), report.points, report.points == 1 ? "" : "s",
                report.failed == 0 ? "the check passes" : "the check FAILS");
  }
  return report.failed == 0 ? 0 : 1;
}

}  // namespace pdem::damper
