// SPDX-License-Identifier: MIT
#include "scene_files.hpp"

#include <algorithm>
#include <system_error>

#include "scene.hpp"

#ifndef PDEM_SOURCE_SCENES
#define PDEM_SOURCE_SCENES "scenes"
#endif

namespace pdem::damper {
namespace {

bool regular_file(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

// Anything at the path, a dangling link or a FIFO too (load_scene says what is wrong with it).
bool present(const std::string& path) {
  std::error_code error;
  return std::filesystem::exists(std::filesystem::symlink_status(path, error));
}

}  // namespace

std::string find_scene(const std::string& name, const std::vector<std::filesystem::path>& folders) {
  if (name.empty()) throw SceneError("scene: an empty name");
  if (name.find('/') != std::string::npos || present(name)) return name;
  // A name, not a path: no ".." or hidden file slips out of the folders.
  if (name.front() == '.' || name.find('\0') != std::string::npos)
    throw SceneError("scene file " + name + ": no such file");
  std::string looked;
  for (const auto& folder : folders) {
    for (const std::string& candidate : {name, name + ".toml"})
      if (regular_file(folder / candidate)) return (folder / candidate).string();
    looked += (looked.empty() ? "" : ", ") + folder.string();
  }
  std::string names;
  for (const std::string& k : scene_names(folders)) names += (names.empty() ? "" : ", ") + k;
  throw SceneError("scene file " + name + ": no such file, nor an installed scene of that name (looked in " +
                   (looked.empty() ? std::string("no folder") : looked) +
                   "; the scenes there: " + (names.empty() ? std::string("none") : names) + ")");
}

std::vector<std::string> scene_names(const std::vector<std::filesystem::path>& folders) {
  std::vector<std::string> known;
  for (const auto& folder : folders) {
    std::error_code error;
    for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
      if (it->path().extension() == ".toml" && regular_file(it->path())) known.push_back(it->path().stem().string());
  }
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  return known;
}

std::vector<std::filesystem::path> executable_scene_folders() {
  std::vector<std::filesystem::path> folders;
  std::error_code error;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) folders.push_back(executable.parent_path().parent_path() / "share" / "pdem" / "scenes");
  folders.emplace_back(PDEM_SOURCE_SCENES);
  return folders;
}

}  // namespace pdem::damper
