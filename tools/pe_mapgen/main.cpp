// pe_mapgen --seed N --out maps/arena [--kind arena|open]: writes <out>.png and <out>.yaml.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "tools/pe_mapgen/mapgen.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pe_mapgen: seeded generator of arena maps (picture + ROS map_server YAML)"};
  std::uint64_t seed = 1;
  std::string out;
  std::string kind = "arena";
  app.add_option("--seed", seed, "first seed to try (the next ones follow if a check fails)")
      ->check(pe::SeedCheck())
      ->capture_default_str();
  app.add_option("--out", out, "output path without extension, e.g. maps/arena")->required();
  app.add_option("--kind", kind, "arena (Fig. 4 like) or open (few obstacles)")
      ->check(CLI::IsMember({"arena", "open"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pe_mapgen: " << e.what() << "\n";
    return pe::kExitBadInput;
  }
  try {
    const pe::mapgen::Kind k = kind == "open" ? pe::mapgen::Kind::kOpen : pe::mapgen::Kind::kArena;
    const pe::mapgen::Layout layout;
    const pe::mapgen::Generated g = pe::mapgen::Generate(k, seed, layout);
    const std::filesystem::path base(out);
    const std::string png = base.string() + ".png";
    if (!cv::imwrite(png, g.picture_bgr)) throw pe::InputError("--out: cannot write " + png);
    std::ofstream yaml(base.string() + ".yaml");
    if (!yaml) throw pe::InputError("--out: cannot write " + base.string() + ".yaml");
    yaml << pe::mapgen::MapYaml(base.filename().string() + ".png", layout, k, g.seed_used);
    std::cout << "pe_mapgen: wrote " << png << " and " << base.string() << ".yaml (seed "
              << g.seed_used << ", " << g.attempts << " attempt(s); the evader's shortest path "
              << "comes within "
              << pe::mapgen::CentreApproachM(g.picture_bgr, layout) / pe::kMetresPerInch
              << " in of the centre)\n";
    return 0;
  } catch (const pe::InputError& e) {
    std::cerr << "pe_mapgen: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_mapgen: " << e.what() << "\n";
    return 1;
  }
}
