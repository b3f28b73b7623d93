#pragma once
// The commit of the source tree this binary was built from (12 hex digits, "-dirty" when tracked
// files differed from it, "unknown" outside git), refreshed on every build.

namespace pe {

const char* GitCommit();

}  // namespace pe
