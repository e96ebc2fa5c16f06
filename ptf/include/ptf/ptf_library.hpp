/// @brief Live user PTFs: a file watcher and the library the panel, the CLI and the walkthrough use.
///
/// PtfLibrary holds the PTF files named (one file, or every `*.ptf.glsl` in a folder), compiles
/// each with a PtfCompiler, and keeps per PTF: the last good compile, the latest error text, the
/// declared parameters and their current values. A file that stops compiling keeps its last good
/// module (the renderer keeps drawing it) and reports the compiler's messages with the user's
/// file lines. Values persist per PTF name in a small JSON file (written atomically on every
/// change; `{"threshold": {"threshold_dbm": -67, "fade": true, "tint": [1, 0.2, 0.1]}}`), so they
/// survive reloads and runs; a saved value that no longer fits the declaration falls back to the
/// default with a log line.
///
/// Single-threaded: call from the render loop. poll() stats the watched files (mtime + size) and
/// lists watched folders; it compiles changed files synchronously.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "ptf/ptf_compiler.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/ptf_source.hpp"

namespace wifixr::ptf {

/// Watches files and folders by polling (mtime + size): no OS-specific notification API.
class FileWatcher {
 public:
  void watch_file(const std::filesystem::path& file);
  /// Every regular file directly in `folder` whose name ends with `suffix`.
  void watch_folder(const std::filesystem::path& folder, std::string suffix);
  /// Files that appeared, changed or disappeared since the previous poll (the first poll reports
  /// every existing file), sorted.
  std::vector<std::filesystem::path> poll();

 private:
  struct Stamp {
    std::filesystem::file_time_type mtime{};
    std::uintmax_t size = 0;
    bool exists = false;
  };
  struct Watched {
    std::filesystem::path path;
    Stamp stamp;
  };
  std::vector<std::filesystem::path> files_;
  std::vector<std::pair<std::filesystem::path, std::string>> folders_;
  std::vector<Watched> known_;
};

inline constexpr const char* kPtfSuffix = ".ptf.glsl";

/// The PTF name of a file: its file name without `.ptf.glsl` (or without its extension).
std::string ptf_name_of(const std::filesystem::path& file);

struct PtfEntry {
  std::string name;
  std::filesystem::path path;
  std::optional<CompiledPtf> good;  ///< last successful compile (what is drawn)
  std::string error;                ///< the latest attempt's messages; empty when it compiled
  std::vector<ParamValue> values;   ///< one per good->source.params
  std::uint64_t generation = 0;     ///< successful compiles so far (module changes)

  [[nodiscard]] const std::vector<ParamDecl>& params() const;
};

class PtfLibrary {
 public:
  /// `values_file` empty: values are not persisted. `compiler` must outlive the library.
  PtfLibrary(PtfCompiler& compiler, std::filesystem::path values_file);

  /// Watches one PTF file (compiled at the next poll). The first PTF added becomes current.
  void add_file(const std::filesystem::path& file);
  /// Watches every *.ptf.glsl in `folder`.
  void add_folder(const std::filesystem::path& folder);

  /// Reloads what changed on disk. True when the current PTF's compiled module changed since the
  /// last time it returned (the caller hands `current()->good` to the renderer).
  bool poll();

  [[nodiscard]] const std::vector<PtfEntry>& entries() const { return entries_; }
  /// The selected entry, or null (built-in PTF).
  [[nodiscard]] const PtfEntry* current() const;
  [[nodiscard]] int current_index() const { return current_; }
  /// Selects by name ("" selects the built-in PTF). The next poll() reports the change.
  Status select(const std::string& name);

  /// The current PTF's declared parameters (empty for none).
  [[nodiscard]] const std::vector<ParamDecl>& params() const;
  [[nodiscard]] std::optional<ParamValue> value(const std::string& name) const;
  /// Sets a parameter of the current PTF (range-checked) and persists it.
  Status set_value(const std::string& name, const ParamValue& value);
  /// Same, from text as typed on a command line ("-67", "true", "(1, 0.2, 0.1)").
  Status set_value_text(const std::string& name, const std::string& text);

  /// Writes the current PTF's parameter values into params.user (nothing for the built-in).
  void write_params(PtfParams& params) const;

  /// The current PTF's latest error text (empty when it compiled).
  [[nodiscard]] std::string last_error() const;
  /// Compile outcomes in order ("name: compiled (12 ms)", "name:3: error ..."); the panel and log show them.
  [[nodiscard]] const std::vector<std::string>& messages() const { return messages_; }

 private:
  void reload(const std::filesystem::path& file);
  void load_saved();
  void save();
  void adopt_values(PtfEntry& e);

  PtfCompiler& compiler_;
  std::filesystem::path values_file_;
  FileWatcher watcher_;
  std::vector<PtfEntry> entries_;
  int current_ = -1;
  bool want_first_ = true;          ///< the first entry compiled becomes current
  std::string first_name_;          ///< name of the first add_file, if any (it wins)
  std::uint64_t reported_generation_ = 0;
  std::filesystem::path reported_path_;  ///< current entry at the last poll (empty: built-in)
  std::vector<std::string> messages_;
  std::string saved_json_;  ///< persisted values (JSON text), parsed lazily per entry
};

}  // namespace wifixr::ptf
