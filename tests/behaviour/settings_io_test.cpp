// Behaviour settings from YAML: defaults when absent, values when present, and an error naming
// the file and field when out of range.
#include <gtest/gtest.h>

#include "agent/behaviour/settings_io.hpp"

namespace pe::behaviour {
namespace {

YamlView View(const std::string& text) { return YamlView(YAML::Load(text), "agent.yaml"); }

TEST(SettingsIoTest, AbsentKeysKeepTheDefaults) {
  const PursuerSettings p = LoadPursuerSettings(View("{}"), 7);
  EXPECT_EQ(p.seeds.num_seeds, 256);
  EXPECT_EQ(p.smart.num_seeds, 64);
  EXPECT_DOUBLE_EQ(p.prediction.window_s, 2.0);
  EXPECT_EQ(p.seed, 7u);
  const EvaderSettings e = LoadEvaderSettings(View("{}"), 3);
  EXPECT_DOUBLE_EQ(e.resume_after_s, 5.0);
}

TEST(SettingsIoTest, PresentKeysAreRead) {
  const YamlView v = View(
      "{seeds: {num_seeds: 128, rays: 90}, pursuer: {window_s: 1.5, rechoose_hz: 1},"
      " evader: {resume_after_s: 8}}");
  const PursuerSettings p = LoadPursuerSettings(v, 1);
  EXPECT_EQ(p.seeds.num_seeds, 128);
  EXPECT_EQ(p.seeds.rays, 90);
  EXPECT_DOUBLE_EQ(p.prediction.window_s, 1.5);
  EXPECT_DOUBLE_EQ(p.rechoose_hz, 1.0);
  const EvaderSettings e = LoadEvaderSettings(v, 1);
  EXPECT_DOUBLE_EQ(e.resume_after_s, 8.0);
  EXPECT_EQ(e.seeds.num_seeds, 128);
}

TEST(SettingsIoTest, OutOfRangeNamesTheFileAndField) {
  try {
    LoadEvaderSettings(View("{evader: {resume_after_s: -1}}"), 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("agent.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("resume_after_s"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace pe::behaviour
