#pragma once
// The message with which the agent configuration loader refuses `yaml` ("" when it loads).

#include <string>

#include "agent/config.hpp"
#include "common/input_error.hpp"

namespace pe::agent {

inline std::string ErrorOf(const std::string& yaml) {
  try {
    ParseAgentConfig(yaml, "a.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pe::agent
