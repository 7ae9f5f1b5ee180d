#include "tamp/common/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace tamp::common {

std::string domainsDir() {
  if (const char* env = std::getenv("TAMP_DATA_DIR"); env != nullptr && *env != '\0') {
    std::string dir = env;
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    return dir;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "tamp" / "domains";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return TAMP_DOMAINS_DIR;
}

}  // namespace tamp::common
