/// @brief Where the bundled default campus lives, and generating it there on first use.
///
/// The default campus is `generate_campus` with seed 1 and default options. It is generated, not
/// shipped, so the repository carries no binary assets; the cache folder's name carries a version
/// (`default-campus-v<kCampusGeneratorVersion>`) that changes whenever the generator's output
/// changes, so a stale cached campus is never shown.
#pragma once

#include <filesystem>

#include "common/result.hpp"

namespace wifixr::assets {

/// `$WIFIXR_CAMPUS_DIR` when set and non-empty, else `$XDG_CACHE_HOME/wifixr/default-campus-vN`,
/// else `$HOME/.cache/wifixr/default-campus-vN`, else `./.wifixr-cache/default-campus-vN`.
std::filesystem::path default_campus_dir();

/// Returns the default campus's `scene.json`, generating the campus first when that file is
/// absent. Generation goes into a temporary sibling folder that is then renamed into place, so a
/// reader (or a concurrent first run) never sees a half-written campus. Fails when the folder
/// exists with other content but no manifest, or cannot be written.
Result<std::filesystem::path> ensure_default_campus();

}  // namespace wifixr::assets
