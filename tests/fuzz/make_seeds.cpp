// fuzz_make_seeds OUT_DIR [TARGET...]: writes the seed corpus of the fuzz targets named (default:
// every target) into OUT_DIR/<target>/, as committed under tests/fuzz/corpus/. Run it through
// tools/regen_fuzz_corpus.sh in the commit that changes a message or file format. Crash inputs
// (crash-*) are found by the fuzzers, not written here.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "tests/fuzz/message_seeds.hpp"

namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string MapInput(const std::string& yaml, const std::string& picture) {
  std::string out;
  out.push_back(static_cast<char>(yaml.size() & 0xff));
  out.push_back(static_cast<char>(yaml.size() >> 8));
  return out + yaml + picture;
}

}  // namespace

int main(int argc, char** argv) {
  const std::set<std::string> all = {"map_loader", "scenario_loader", "sim_command", "agent_frame"};
  if (argc < 2) {
    std::cerr << "usage: fuzz_make_seeds OUT_DIR [TARGET...]\n";
    return 2;
  }
  std::set<std::string> targets(argv + 2, argv + argc);
  for (const std::string& t : targets) {
    if (all.count(t) == 0) {
      std::cerr << "fuzz_make_seeds: unknown target '" << t
                << "' (map_loader, scenario_loader, sim_command, agent_frame)\n";
      return 2;
    }
  }
  if (targets.empty()) targets = all;
  const fs::path out = argv[1];
  const auto wanted = [&](const std::string& t) { return targets.count(t) > 0; };
  if (wanted("map_loader")) {
    // Small pictures (fast to fuzz) with both classification rules.
    cv::Mat pic(16, 16, CV_8UC3, cv::Scalar(255, 255, 255));
    pic(cv::Rect(4, 4, 6, 2)).setTo(cv::Scalar(0, 0, 0));
    std::vector<uchar> png;
    cv::imencode(".png", pic, png);
    const std::string png_bytes(png.begin(), png.end());
    const std::string colours =
        "image: pic.png\nresolution: 0.0254\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\nobstacle_colours:\n"
        "  - {min_rgb: [0, 0, 0], max_rgb: [100, 100, 100]}\n";
    const std::string grey =
        "image: pic.png\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: 1\n"
        "occupied_thresh: 0.5\nfree_thresh: 0.2\n";
    Write(out / "map_loader" / "colours", MapInput(colours, png_bytes));
    Write(out / "map_loader" / "grey", MapInput(grey, png_bytes));
  }
  if (wanted("scenario_loader")) {
    // The shipped scenarios. The fuzzer reads its input from a scratch folder in which maps/ is
    // the source tree's (FuzzScenarioLoader), so the map path holds no checkout's location.
    for (const char* name : {"arena_0pct", "open"}) {
      std::string text =
          ReadFile(fs::path(PE_SOURCE_DIR) / "maps/scenarios" / (std::string(name) + ".yaml"));
      const auto at = text.find("../");
      text.replace(at, 3, "maps/");
      Write(out / "scenario_loader" / name, text);
    }
  }
  for (const auto& [name, bytes] : pe::fuzz::MessageSeeds()) {
    if (wanted(name.substr(0, name.find('/')))) Write(out / name, bytes);
  }
  return 0;
}
