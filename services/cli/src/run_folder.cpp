// Run folder names and layout.
#include "passid/cli/run_folder.hpp"

#include "passid/config/atomic_file.hpp"

#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace passid::cli {
namespace fs = std::filesystem;

std::string defaultRunDirectory(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  return (fs::path("runs") / (name + "-" + stamp)).string();
}

void makeRunFolder(const std::string& dir) {
  for (const char* sub : {"", "topics", "logs", "plots"}) {
    const fs::path p = fs::path(dir) / sub;
    std::error_code ec;
    fs::create_directories(p, ec);
    if (ec || !fs::is_directory(p))
      throw std::runtime_error("cannot create the run folder " + p.string() + ": " + ec.message());
  }
}

void writeJsonFile(const std::string& path, const nlohmann::json& j) {
  config::writeFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace passid::cli
