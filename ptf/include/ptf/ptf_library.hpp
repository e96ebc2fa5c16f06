/// @brief Live user PTFs: a file watcher and the library the panel, the CLI and the walkthrough use.
///
/// PtfLibrary holds the PTF files named (one file, or every `*.ptf.glsl` in a folder), compiles
/// each with a PtfCompiler, and keeps per PTF: the last good compile, the latest error text, the
/// declared parameters and their current values. A file that stops compiling keeps its last good
/// module (the renderer keeps drawing it) and reports the compiler's messages with the user's
/// file lines. Values persist per PTF name in a small JSON file
/// (`{"threshold": {"threshold_dbm": -67, "fade": true, "tint": [1, 0.2, 0.1]}}`, written
/// atomically), so they survive reloads and runs; a saved value that no longer fits the
/// declaration falls back to the default with a log line. Saves are debounced: a change is written
/// at once when the last write is older than `save_interval`, else by a later update() once it is,
/// by flush_values(), or by the destructor — so dragging a slider writes at most twice a second.
///
/// Threads: every public member is called from one thread (the render loop). With
/// `PtfLibraryOptions::background`, files are read, parsed and compiled on the library's own worker
/// thread (a BackgroundWorker, the only user of the compiler then); update() only stats files, queues
/// changed ones and applies finished compiles, so a frame never waits for glslang. Until a new
/// compile is applied the entry's last good module stays what is drawn. Without `background`
/// (the default: CLI, tests) update() compiles changed files synchronously.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/background_worker.hpp"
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
  bool compiling = false;           ///< a newer version of the file is being compiled (background)

  [[nodiscard]] const std::vector<ParamDecl>& params() const;
};

struct PtfLibraryOptions {
  /// Compile on a worker thread (the walkthrough); false: synchronously inside update().
  bool background = false;
  /// Shortest time between two writes of the values file.
  std::chrono::milliseconds save_interval{500};
  /// The clock the save debounce reads (tests pass a fake one); empty: steady_clock::now.
  std::function<std::chrono::steady_clock::time_point()> clock;
  /// Test hook, run on the compiling thread before each file is read and compiled.
  std::function<void(const std::filesystem::path&)> before_compile;
};

class PtfLibrary {
 public:
  /// `values_file` empty: values are not persisted. `compiler` must outlive the library; with
  /// `options.background` nothing else may use it while the library lives.
  PtfLibrary(PtfCompiler& compiler, std::filesystem::path values_file, PtfLibraryOptions options = {});
  /// Waits for a compile in progress (queued ones are dropped), then writes unsaved values.
  ~PtfLibrary();
  PtfLibrary(const PtfLibrary&) = delete;
  PtfLibrary& operator=(const PtfLibrary&) = delete;

  /// Watches one PTF file (compiled at the next poll). The first PTF added becomes current.
  void add_file(const std::filesystem::path& file);
  /// Watches every *.ptf.glsl in `folder`.
  void add_folder(const std::filesystem::path& folder);

  /// One step of the render loop: with `check_files`, stats the watched files and (re)compiles the
  /// changed ones (queued when in the background); applies finished background compiles and
  /// writes the values file when a debounced save is due. True when the current PTF's compiled
  /// module changed since the last time it returned (a new compile, or a new selection): the
  /// caller hands `current()->good` to the renderer.
  bool update(bool check_files);
  /// update(true).
  bool poll() { return update(true); }
  /// Blocks until every queued compile has finished, then update(false). For start-up (nothing
  /// drawn yet) and tests; a no-op wait without `background`.
  bool wait_for_compiles();
  /// Whether a background compile is queued or running.
  [[nodiscard]] bool compiling() const;

  [[nodiscard]] const std::vector<PtfEntry>& entries() const { return entries_; }
  /// The selected entry, or null (built-in PTF).
  [[nodiscard]] const PtfEntry* current() const;
  [[nodiscard]] int current_index() const { return current_; }
  /// Selects by name ("" selects the built-in PTF). The next poll() reports the change.
  Status select(const std::string& name);

  /// The current PTF's declared parameters (empty for none).
  [[nodiscard]] const std::vector<ParamDecl>& params() const;
  [[nodiscard]] std::optional<ParamValue> value(const std::string& name) const;
  /// Sets a parameter of the current PTF (range-checked) and persists it (debounced, see above).
  Status set_value(const std::string& name, const ParamValue& value);
  /// Same, from text as typed on a command line ("-67", "true", "(1, 0.2, 0.1)").
  Status set_value_text(const std::string& name, const std::string& text);

  /// Writes the current PTF's parameter values into params.user (nothing for the built-in).
  void write_params(PtfParams& params) const;

  /// The current PTF's latest error text (empty when it compiled).
  [[nodiscard]] std::string last_error() const;
  /// Compile outcomes in order ("name: compiled (12 ms)", "name:3: error ..."); the panel and log show them.
  [[nodiscard]] const std::vector<std::string>& messages() const { return messages_; }

  /// Writes unsaved values now (also done by update() when due, and by the destructor).
  void flush_values();
  /// Writes of the values file so far.
  [[nodiscard]] std::uint64_t values_writes() const { return values_writes_; }

 private:
  struct Done {
    std::filesystem::path path;
    std::uint64_t seq = 0;
    Result<CompiledPtf> result;
  };
  PtfEntry& entry_for(const std::filesystem::path& file);
  void submit(const std::filesystem::path& file);
  Result<CompiledPtf> compile_file(const std::filesystem::path& file);  ///< any thread
  void apply(Done done);
  void load_saved();
  void save();
  void save_if_due();
  [[nodiscard]] std::chrono::steady_clock::time_point now() const;
  void adopt_values(PtfEntry& e);

  PtfCompiler& compiler_;
  std::filesystem::path values_file_;
  PtfLibraryOptions options_;
  FileWatcher watcher_;
  std::vector<PtfEntry> entries_;
  int current_ = -1;
  bool want_first_ = true;  ///< the first entry compiled becomes current
  std::string first_name_;  ///< name of the first add_file, if any (it wins)
  std::uint64_t reported_generation_ = 0;
  std::filesystem::path reported_path_;  ///< current entry at the last poll (empty: built-in)
  std::vector<std::string> messages_;
  std::string saved_json_;  ///< persisted values (JSON text), parsed lazily per entry
  bool values_dirty_ = false;
  std::optional<std::chrono::steady_clock::time_point> last_save_;
  std::uint64_t values_writes_ = 0;
  std::uint64_t next_seq_ = 0;
  std::map<std::filesystem::path, std::uint64_t> latest_seq_;  ///< newest submission per file

  mutable std::mutex done_mutex_;
  std::vector<Done> done_;                    ///< finished background compiles, applied by update()
  std::unique_ptr<BackgroundWorker> worker_;  ///< background only; last: stopped before the rest goes
};

}  // namespace wifixr::ptf
