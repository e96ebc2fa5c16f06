/// @brief Run-time PTF compiler: splices a user PTF into the volume shader and compiles it to
/// SPIR-V with the glslang library; caches the result by content hash in memory and on disk.
///
/// Splice (fragment stage): the host's `#version` line, `#define PTF_USER 1` (ptf.glsl then routes
/// the march's `ptf_evaluate` calls to `ptf_user_entry`; the built-in stays callable as
/// `ptf_builtin`), `#define PTF_EVERY_SAMPLE true` for `@march every_sample`, the rest of the host
/// with its `#include "..."` expanded from the embedded sources, the parameter globals and their
/// loader, then `#line 1 "<file>"` and the user's text unchanged — so glslang reports the user's
/// own line numbers, and messages are mapped back to the user's file name — and last
/// `ptf_user_entry` (load the parameters, call ptf_user), which the march's calls reach.
///
/// Cache: key = FNV-1a 64 of the spliced text and the compiler/target identity. Memory first, then
/// `<cache_dir>/<key>.spv` (written atomically; a corrupt or truncated file is ignored and
/// rewritten). Not thread-safe: one compiler per thread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/result.hpp"
#include "ptf/embedded_text.hpp"
#include "ptf/ptf_source.hpp"

namespace wifixr::ptf {

/// The shader a PTF is spliced into: a fragment-stage main file and the files it includes.
struct HostShader {
  std::string main_name;               ///< e.g. "volume.frag"
  std::string main_text;               ///< starts with its `#version` line
  std::vector<EmbeddedText> includes;  ///< resolvable `#include "name"` targets
};

enum class CacheHit { kNone, kMemory, kDisk };
const char* cache_hit_name(CacheHit hit);

struct CompiledPtf {
  PtfSource source;
  std::shared_ptr<const std::vector<std::uint32_t>> spirv;
  std::string key;  ///< content hash (hex), also the disk cache's file stem
  CacheHit cache = CacheHit::kNone;
  double milliseconds = 0.0;  ///< wall time of this compile() call
};

class PtfCompiler {
 public:
  /// `cache_dir` empty: memory cache only.
  explicit PtfCompiler(HostShader host, std::filesystem::path cache_dir = default_cache_dir());

  /// Compiles (or finds in a cache). Errors: `where` = "<user file>:<line>" of the first
  /// message, `reason` = that message, then every further message on its own line as
  /// "<file>:<line>: <text>".
  Result<CompiledPtf> compile(const PtfSource& source);

  /// The full spliced GLSL (for `wifixr ptf check --dump` and tests).
  [[nodiscard]] std::string splice(const PtfSource& source) const;

  void clear_memory_cache() { memory_.clear(); }
  [[nodiscard]] const std::filesystem::path& cache_dir() const { return cache_dir_; }

  /// $WIFIXR_PTF_CACHE, else $XDG_CACHE_HOME/wifixr/ptf, else ~/.cache/wifixr/ptf (empty if no home).
  static std::filesystem::path default_cache_dir();

 private:
  HostShader host_;
  std::string host_body_;  ///< host after its #version line, includes expanded
  std::string version_line_;
  std::filesystem::path cache_dir_;
  std::unordered_map<std::string, std::shared_ptr<const std::vector<std::uint32_t>>> memory_;
};

}  // namespace wifixr::ptf
