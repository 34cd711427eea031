// SPDX-License-Identifier: MIT
#pragma once
// Where a scene named without a path is found: `pdem run paper-optimum`
// and pdem.run(scene="paper-optimum") take the installed scenes by name, as
// a path (anything with a '/', or a file that exists as given) is taken as
// it is.

#include <filesystem>
#include <string>
#include <vector>

namespace pdem::damper {

// The scene file `name` stands for: `name` itself where anything is there or
// it holds a '/'; else FOLDER/name, then FOLDER/name.toml, in the folders in order.
// Throws SceneError naming the folders and the scenes they hold where none is found.
std::string find_scene(const std::string& name, const std::vector<std::filesystem::path>& folders);

// The scenes the folders hold, by name (their .toml files less the extension), sorted, each once.
std::vector<std::string> scene_names(const std::vector<std::filesystem::path>& folders);

// The folders the CLI looks in: PREFIX/share/pdem/scenes beside the running
// executable (PREFIX/bin/pdem), then the source tree's scenes/ it was built from.
std::vector<std::filesystem::path> executable_scene_folders();

}  // namespace pdem::damper
