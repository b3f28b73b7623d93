#include "common/yaml_fields.hpp"

#include <gtest/gtest.h>

namespace pe {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlFields, ErrorsNameFileAndField) {
  const YamlView v(YAML::Load("a: 1.5\nb: x\nrobots: [{speed: -1}]"), "s.yaml");
  EXPECT_DOUBLE_EQ(v.Double("a", 0, 2), 1.5);
  EXPECT_EQ(ErrorOf([&] { v.Double("b", 0, 2); }), "s.yaml: b: expected a number, got 'x'");
  EXPECT_EQ(ErrorOf([&] { v.Double("c", 0, 2); }), "s.yaml: c: missing required field");
  EXPECT_EQ(ErrorOf([&] { v.Double("a", 0, 1); }), "s.yaml: a: value 1.5 is outside [0, 1]");
  EXPECT_EQ(ErrorOf([&] { v.Child("robots").Element(0).Double("speed", 0, 5); }),
            "s.yaml: robots[0].speed: value -1 is outside [0, 5]");
  EXPECT_DOUBLE_EQ(v.Double("c", 0, 2, 0.25), 0.25);
  EXPECT_EQ(ErrorOf([&] { v.Int("a", 0, 5); }), "s.yaml: a: expected an integer, got '1.5'");
}

// A typo is an error naming the file, the key and the nearest key the loader knows, not a silent
// default.
TEST(YamlFields, UnknownKeysAreRejectedWithTheNearestKnownKey) {
  const YamlView v(YAML::Load("speed_mps: 1\nrobots: [{id: A, lenght_m: 2}]"), "s.yaml");
  EXPECT_DOUBLE_EQ(v.Double("speed_mps", 0, 2, 0.5), 1.0);
  const YamlView robot = v.Child("robots").Element(0);
  EXPECT_EQ(robot.String("id"), "A");
  EXPECT_DOUBLE_EQ(robot.Double("length_m", 0, 5, 0.4), 0.4);  // the typo leaves the default
  EXPECT_DOUBLE_EQ(robot.Double("base_m", 0, 5, 0.3), 0.3);
  EXPECT_EQ(ErrorOf([&] { v.RejectUnknownKeys(); }),
            "s.yaml: robots[0].lenght_m: unknown key (did you mean 'length_m'?)");
}

TEST(YamlFields, KeysTestedOrReadRawAreKnown) {
  const YamlView v(YAML::Load("a: [1, 2]\nb: {c: 1}\nflag: 0"), "s.yaml");
  EXPECT_TRUE(v.Raw("a").IsSequence());
  EXPECT_TRUE(v.Has("flag"));
  EXPECT_FALSE(v.Has("absent"));
  EXPECT_FALSE(v.Raw("absent"));
  EXPECT_FALSE(v.Has("absent")) << "Raw must not insert the key it looked for";
  EXPECT_EQ(ErrorOf([&] { v.RejectUnknownKeys(); }), "s.yaml: b: unknown key (did you mean 'a'?)");
  EXPECT_EQ(v.Child("b").Int("c", 0, 5), 1);
  EXPECT_EQ(ErrorOf([&] { v.RejectUnknownKeys(); }), "");
}

TEST(YamlFields, NearestWordIsTheSmallestEditDistance) {
  EXPECT_EQ(NearestWord("max_wheel_speed_mp", {"length_m", "max_wheel_speed_mps", "base_m"}),
            "max_wheel_speed_mps");
  EXPECT_EQ(NearestWord("tick", {"tick_hz", "time_limit_s"}), "tick_hz");
  EXPECT_EQ(NearestWord("x", {}), "");
}

TEST(YamlFields, MissingAndCorruptFilesAreNamed) {
  EXPECT_EQ(ErrorOf([] { YamlView::LoadFile("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: file not found");
}

}  // namespace
}  // namespace pe
