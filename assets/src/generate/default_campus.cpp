// @brief default_campus_dir / ensure_default_campus: generate once into a temp folder, rename into place.
#include "assets/generate/default_campus.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "assets/generate/campus_generator.hpp"

namespace wifixr::assets {

namespace fs = std::filesystem;

namespace {
const std::string kFolder = "default-campus-v" + std::to_string(kCampusGeneratorVersion);

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return (v && *v) ? v : nullptr;
}
}  // namespace

fs::path default_campus_dir() {
  if (const char* d = env("WIFIXR_CAMPUS_DIR")) return fs::path(d);
  if (const char* x = env("XDG_CACHE_HOME")) return fs::path(x) / "wifixr" / kFolder;
  if (const char* h = env("HOME")) return fs::path(h) / ".cache" / "wifixr" / kFolder;
  return fs::path(".wifixr-cache") / kFolder;
}

Result<fs::path> ensure_default_campus() {
  const fs::path dir = default_campus_dir();
  const fs::path manifest = dir / "scene.json";
  std::error_code ec;
  if (fs::is_regular_file(manifest, ec)) return manifest;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    return fail(dir.string(),
                "exists but holds no scene.json; remove it so the default campus can be generated");
  }
  if (dir.has_parent_path()) {
    fs::create_directories(dir.parent_path(), ec);
    if (ec) return fail(dir.parent_path().string(), "cannot create folder: " + ec.message());
  }
  fs::path tmp = dir;
  tmp += ".tmp." + std::to_string(::getpid());
  fs::remove_all(tmp, ec);
  auto generated = generate_campus(tmp, default_campus_options());
  if (!generated) {
    fs::remove_all(tmp, ec);
    return generated.error();
  }
  fs::remove(dir, ec);  // an empty leftover folder would block the rename
  fs::rename(tmp, dir, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove_all(tmp, ignore);
    // Another process may have won the race; its campus is as good as ours.
    if (fs::is_regular_file(manifest, ignore)) return manifest;
    return fail(dir.string(), "cannot move the generated campus into place: " + ec.message());
  }
  return manifest;
}

}  // namespace wifixr::assets
