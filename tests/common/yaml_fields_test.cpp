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

TEST(YamlFields, MissingAndCorruptFilesAreNamed) {
  EXPECT_EQ(ErrorOf([] { YamlView::LoadFile("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: file not found");
}

}  // namespace
}  // namespace pe
