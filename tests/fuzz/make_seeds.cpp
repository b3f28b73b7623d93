// fuzz_make_seeds OUT_DIR: writes the seed corpus of every fuzz target (committed under
// tests/fuzz/corpus/<target>/; run again only when the message or file formats change).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <pe/motor_command_t.hpp>
#include <sstream>

#include "tests/fuzz/fuzz_frame.hpp"

namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

template <typename T>
std::string Encode(const T& m) {
  std::string b(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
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
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds OUT_DIR\n";
    return 2;
  }
  const fs::path out = argv[1];
  // Map loader: small pictures (fast to fuzz) with both classification rules.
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
  // Scenario loader: the shipped scenarios, their map made absolute.
  for (const char* name : {"arena_0pct", "open"}) {
    std::string text =
        ReadFile(fs::path(PE_SOURCE_DIR) / "maps/scenarios" / (std::string(name) + ".yaml"));
    const auto at = text.find("../");
    text.replace(at, 3, std::string(PE_SOURCE_DIR) + "/maps/");
    Write(out / "scenario_loader" / name, text);
  }
  // Simulator command: good, NaN, huge, wrong nonce.
  pe::motor_command_t c;
  c.nonce = 4242;
  c.utime = 50000;
  c.tick = 1;
  c.robot_id = "E1";
  c.left = 0.5;
  c.right = -0.25;
  Write(out / "sim_command" / "good", Encode(c));
  c.left = 1e300;
  Write(out / "sim_command" / "huge", Encode(c));
  c.nonce = 1;
  Write(out / "sim_command" / "foreign", Encode(c));
  // Agent frame: the next tick after the handshake, and one that sees nothing.
  Write(out / "agent_frame" / "tick1", Encode(pe::fuzz::ValidFrame(1, pe::fuzz::kFuzzNonce)));
  pe::sensor_frame_t f = pe::fuzz::ValidFrame(2, pe::fuzz::kFuzzNonce);
  f.ray_hit.assign(180, 1);
  Write(out / "agent_frame" / "walls", Encode(f));
  return 0;
}
