#pragma once
// The version every program reports (--version, the services' Hello, summary.json): the project's
// version and the git commit it was built from, "0.1.0+g7c7bff8cd34a" ("-dirty" appended when
// tracked files differed from that commit; the version alone outside a git clone), so that a
// result names the code that made it (config/build_version.cmake).
namespace floe {
const char* build_version();
}  // namespace floe
