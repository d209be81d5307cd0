// installedDataDir, configDir, dataFile: the executable's place decides.
#include "passid/config/paths.hpp"

#include <filesystem>
#include <system_error>

namespace passid::config {
namespace fs = std::filesystem;

std::string installedDataDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path data = exe.parent_path().parent_path() / PASSID_DATA_INSTALL_DIR;
  if (!fs::is_directory(data / "config", ec)) return "";
  return data.lexically_normal().string();
}

std::string configDir() {
  const std::string installed = installedDataDir();
  return installed.empty() ? std::string(PASSID_SOURCE_DIR) + "/config" : installed + "/config";
}

std::string dataFile(const std::string& installed_path, const std::string& source_path) {
  const std::string installed = installedDataDir();
  return installed.empty() ? std::string(PASSID_SOURCE_DIR) + "/" + source_path
                           : installed + "/" + installed_path;
}

}  // namespace passid::config
