// SPDX-License-Identifier: MIT
// libFuzzer target for the text pdem takes from its users. The whole input is
// a scene file (parse_scene, load_scene's rules); each NUL-separated piece,
// as one command-line argument can be (an argument holds no NUL), is a --set
// override, an --f list, a --grid axis whose values are then applied as
// overrides (as sweep_cases does) and a --shard.
//
// These may refuse input only with pdem::damper::SceneError or pdem::Error.
// Any other exception escapes to libFuzzer, and is a finding, as is a crash, a
// sanitizer report, a broken invariant below (abort), a timeout or a memory
// blow-up. Run it with tests/fuzz/run_fuzz.sh (see tests/fuzz/README.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "pdem/error.hpp"
#include "scene.hpp"
#include "sweep.hpp"

namespace {

using pdem::damper::Scene;

// Runs f; a refusal of the two documented kinds is an answer, not a finding.
template <class F>
void refusals_allowed(F&& f) {
  try {
    f();
  } catch (const pdem::damper::SceneError&) {
  } catch (const pdem::Error&) {
  }
}

[[noreturn]] void broken(const char* what, const std::string& piece) {
  std::fprintf(stderr, "fuzz_scene: %s for piece '%s'\n", what, piece.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace d = pdem::damper;
  const std::string_view input(reinterpret_cast<const char*>(data), size);

  Scene scene;
  refusals_allowed([&] { scene = d::parse_scene(input, "fuzz.toml"); });

  for (std::size_t start = 0; start <= input.size();) {
    std::size_t end = input.find('\0', start);
    if (end == std::string_view::npos) end = input.size();
    const std::string piece(input.substr(start, end - start));
    start = end + 1;

    // Like repeated --set: an accepted override stays for the next pieces.
    refusals_allowed([&] {
      Scene next = scene;
      d::apply_override(next, piece);
      scene = next;
    });
    refusals_allowed([&] {
      const std::vector<double> values = d::parse_list(piece, "--f");
      if (values.empty()) broken("parse_list returned no values", piece);
      for (double v : values)
        if (!std::isfinite(v)) broken("parse_list returned a non-finite value", piece);
    });
    refusals_allowed([&] {
      const d::GridAxis axis = d::parse_grid(piece);
      Scene s = scene;
      for (const std::string& value : axis.values) d::apply_override(s, axis.key + "=" + value);
    });
    refusals_allowed([&] {
      const d::Shard shard = d::parse_shard(piece);
      if (shard.index < 1 || shard.index > shard.count) broken("parse_shard broke 1 <= K <= N", piece);
    });
  }
  return 0;
}
