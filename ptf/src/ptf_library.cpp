// @brief FileWatcher (mtime + size polling) and PtfLibrary (compile on change, in the background or
// not; last good; values with debounced persistence).
#include "ptf/ptf_library.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/json_guard.hpp"
#include "common/read_file.hpp"

namespace wifixr::ptf {
namespace fs = std::filesystem;

void FileWatcher::watch_file(const fs::path& file) {
  files_.push_back(file);
}

void FileWatcher::watch_folder(const fs::path& folder, std::string suffix) {
  folders_.emplace_back(folder, std::move(suffix));
}

std::vector<fs::path> FileWatcher::poll() {
  std::vector<fs::path> now = files_;
  std::error_code ec;
  for (const auto& [folder, suffix] : folders_) {
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string n = it->path().filename().string();
      if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0 &&
          it->is_regular_file(ec))
        now.push_back(it->path());
    }
  }
  std::sort(now.begin(), now.end());
  now.erase(std::unique(now.begin(), now.end()), now.end());
  std::vector<fs::path> changed;
  std::vector<Watched> next;
  for (const auto& p : now) {
    Stamp st;
    st.exists = fs::is_regular_file(p, ec);
    if (st.exists) {
      st.mtime = fs::last_write_time(p, ec);
      st.size = fs::file_size(p, ec);
    }
    const auto old =
        std::find_if(known_.begin(), known_.end(), [&](const Watched& w) { return w.path == p; });
    if (old == known_.end()
            ? st.exists
            : (old->stamp.exists != st.exists || old->stamp.mtime != st.mtime || old->stamp.size != st.size))
      changed.push_back(p);
    next.push_back({p, st});
  }
  for (const auto& w : known_)  // vanished from a folder listing
    if (w.stamp.exists &&
        std::none_of(next.begin(), next.end(), [&](const Watched& n) { return n.path == w.path; }))
      changed.push_back(w.path);
  known_ = std::move(next);
  std::sort(changed.begin(), changed.end());
  return changed;
}

std::string ptf_name_of(const fs::path& file) {
  std::string n = file.filename().string();
  const std::string suffix = kPtfSuffix;
  if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
    return n.substr(0, n.size() - suffix.size());
  return file.stem().string();
}

const std::vector<ParamDecl>& PtfEntry::params() const {
  static const std::vector<ParamDecl> none;
  return good ? good->source.params : none;
}

PtfLibrary::PtfLibrary(PtfCompiler& compiler, fs::path values_file, PtfLibraryOptions options)
    : compiler_(compiler), values_file_(std::move(values_file)), options_(std::move(options)) {
  load_saved();
  if (options_.background) worker_ = std::make_unique<BackgroundWorker>();
}

PtfLibrary::~PtfLibrary() {
  worker_.reset();
  flush_values();
}

void PtfLibrary::add_file(const fs::path& file) {
  watcher_.watch_file(file);
  if (first_name_.empty()) first_name_ = ptf_name_of(file);
}

void PtfLibrary::add_folder(const fs::path& folder) {
  watcher_.watch_folder(folder, kPtfSuffix);
}

void PtfLibrary::load_saved() {
  saved_json_.clear();
  if (values_file_.empty()) return;
  const auto read = read_file(values_file_, "saved PTF values");
  if (!read) return;
  const std::string& text = *read;
  const bool shallow = json_nesting_ok(values_file_.string(), text).ok();
  const auto j = shallow ? nlohmann::json::parse(text, nullptr, false) : nlohmann::json(nullptr);
  if (j.is_discarded() || !j.is_object()) {
    messages_.push_back(values_file_.string() +
                        ": not a JSON object; saved PTF values ignored (kept on disk until a value is set)");
    return;
  }
  saved_json_ = text;
}

// Values for a freshly compiled entry: the previous values by name (reload), else saved, else default.
void PtfLibrary::adopt_values(PtfEntry& e) {
  const auto& decls = e.good->source.params;
  std::vector<ParamValue> values;
  const nlohmann::json saved =
      saved_json_.empty() ? nlohmann::json::object() : nlohmann::json::parse(saved_json_);
  const nlohmann::json* mine = saved.contains(e.name) && saved[e.name].is_object() ? &saved[e.name] : nullptr;
  for (const auto& d : decls) {
    ParamValue v = d.default_value;
    if (mine && mine->contains(d.name)) {
      const auto& j = (*mine)[d.name];
      ParamValue s;
      bool shaped = false;
      if (d.type == ParamType::kColor && j.is_array() && j.size() == 3 && j[0].is_number() &&
          j[1].is_number() && j[2].is_number()) {
        s.v = {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
        shaped = true;
      } else if (d.type == ParamType::kBool && j.is_boolean()) {
        s.v.x = j.get<bool>() ? 1.0f : 0.0f;
        shaped = true;
      } else if ((d.type == ParamType::kFloat || d.type == ParamType::kInt) && j.is_number()) {
        s.v.x = j.get<float>();
        shaped = true;
      }
      if (shaped && check_param_value(d, s).ok()) {
        v = s;
      } else {
        messages_.push_back(e.name + ": saved value of `" + d.name +
                            "` does not fit its declaration; using the default " +
                            format_param_value(d, d.default_value));
      }
    }
    values.push_back(v);
  }
  e.values = std::move(values);
}

void PtfLibrary::save() {
  if (values_file_.empty()) return;
  nlohmann::json j = saved_json_.empty() ? nlohmann::json::object() : nlohmann::json::parse(saved_json_);
  for (const auto& e : entries_) {
    if (!e.good) continue;
    nlohmann::json mine = nlohmann::json::object();
    const auto& decls = e.good->source.params;
    for (std::size_t i = 0; i < decls.size() && i < e.values.size(); ++i) {
      const auto& v = e.values[i].v;
      switch (decls[i].type) {
        case ParamType::kBool:
          mine[decls[i].name] = v.x != 0.0f;
          break;
        case ParamType::kInt:
          mine[decls[i].name] = int(v.x);
          break;
        case ParamType::kFloat:
          mine[decls[i].name] = v.x;
          break;
        case ParamType::kColor:
          mine[decls[i].name] = {v.x, v.y, v.z};
          break;
      }
    }
    j[e.name] = mine;
  }
  values_dirty_ = false;
  last_save_ = now();
  ++values_writes_;
  if (auto s = write_file_atomic(values_file_, j.dump(2) + "\n"); !s.ok())
    messages_.push_back(s.error().message());
}

std::chrono::steady_clock::time_point PtfLibrary::now() const {
  return options_.clock ? options_.clock() : std::chrono::steady_clock::now();
}

void PtfLibrary::save_if_due() {
  if (values_dirty_ && (!last_save_ || now() - *last_save_ >= options_.save_interval)) save();
}

void PtfLibrary::flush_values() {
  if (values_dirty_) save();
}

PtfEntry& PtfLibrary::entry_for(const fs::path& file) {
  auto it = std::find_if(entries_.begin(), entries_.end(), [&](const PtfEntry& e) { return e.path == file; });
  if (it != entries_.end()) return *it;
  PtfEntry e;
  e.name = ptf_name_of(file);
  e.path = file;
  entries_.push_back(std::move(e));
  return entries_.back();
}

Result<CompiledPtf> PtfLibrary::compile_file(const fs::path& file) {
  if (options_.before_compile) options_.before_compile(file);
  auto src = load_ptf_source(file.string());
  return src.ok() ? compiler_.compile(*src) : Result<CompiledPtf>(src.error());
}

void PtfLibrary::submit(const fs::path& file) {
  PtfEntry& e = entry_for(file);
  const std::uint64_t seq = ++next_seq_;
  latest_seq_[file] = seq;
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    e.compiling = false;
    e.error = file.string() + ": file removed (the last good version stays in use)";
    messages_.push_back(e.error);
    return;
  }
  if (!options_.background) {
    apply({file, seq, compile_file(file)});
    return;
  }
  e.compiling = true;
  worker_->post(file.string(), [this, file, seq] {  // replaces a queued older version of the file
    Done done{file, seq, compile_file(file)};
    std::lock_guard lock(done_mutex_);
    done_.push_back(std::move(done));
  });
}

void PtfLibrary::apply(Done done) {
  const auto latest = latest_seq_.find(done.path);
  if (latest == latest_seq_.end() || latest->second != done.seq) return;  // a newer version was queued
  PtfEntry& e = entry_for(done.path);
  e.compiling = false;
  if (!done.result.ok()) {
    e.error = done.result.error().message();
    messages_.push_back(e.error + (e.good ? "\n(" + e.name + ": the last good version stays in use)" : ""));
    return;
  }
  // Keep the user's values across a reload where the parameter still exists with the same type.
  std::vector<std::pair<ParamDecl, ParamValue>> before;
  for (std::size_t i = 0; i < e.params().size() && i < e.values.size(); ++i)
    before.emplace_back(e.params()[i], e.values[i]);
  e.good = std::move(done.result).value();
  e.error.clear();
  ++e.generation;
  adopt_values(e);
  for (std::size_t i = 0; i < e.good->source.params.size(); ++i) {
    const auto& d = e.good->source.params[i];
    for (const auto& [od, ov] : before)
      if (od.name == d.name && od.type == d.type && check_param_value(d, ov).ok()) e.values[i] = ov;
  }
  std::ostringstream msg;
  msg << e.name << ": " << cache_hit_name(e.good->cache) << " (" << int(e.good->milliseconds + 0.5) << " ms)";
  messages_.push_back(msg.str());
}

bool PtfLibrary::update(bool check_files) {
  const fs::path selected = current() ? current()->path : fs::path{};
  if (check_files)
    for (const auto& f : watcher_.poll()) submit(f);
  std::vector<Done> finished;
  if (options_.background) {
    std::lock_guard lock(done_mutex_);
    finished.swap(done_);
  }
  for (auto& d : finished) apply(std::move(d));
  std::sort(entries_.begin(), entries_.end(),
            [](const PtfEntry& a, const PtfEntry& b) { return a.name < b.name; });
  for (std::size_t i = 0; i < entries_.size() && !selected.empty(); ++i)
    if (entries_[i].path == selected) current_ = int(i);
  if (want_first_ && current_ < 0 && !entries_.empty()) {
    want_first_ = false;
    const std::string pick = first_name_.empty() ? entries_.front().name : first_name_;
    (void)select(pick);
  }
  save_if_due();
  const std::uint64_t gen = current() && current()->good ? current()->generation : 0;
  const fs::path now_path = current() ? current()->path : fs::path{};
  const bool changed = now_path != reported_path_ || gen != reported_generation_;
  reported_path_ = now_path;
  reported_generation_ = gen;
  return changed;
}

bool PtfLibrary::wait_for_compiles() {
  if (worker_) worker_->wait_idle();
  return update(false);
}

bool PtfLibrary::compiling() const {
  if (!worker_) return false;
  std::lock_guard lock(done_mutex_);
  return worker_->busy() || !done_.empty();
}

const PtfEntry* PtfLibrary::current() const {
  return current_ >= 0 && current_ < int(entries_.size()) ? &entries_[std::size_t(current_)] : nullptr;
}

Status PtfLibrary::select(const std::string& name) {
  if (name.empty()) {
    current_ = -1;
    want_first_ = false;
    return Ok{};
  }
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].name == name) {
      current_ = int(i);
      want_first_ = false;
      return Ok{};
    }
  return fail(name, "no such PTF in the library");
}

const std::vector<ParamDecl>& PtfLibrary::params() const {
  static const std::vector<ParamDecl> none;
  return current() ? current()->params() : none;
}

std::optional<ParamValue> PtfLibrary::value(const std::string& name) const {
  const auto* e = current();
  if (!e) return std::nullopt;
  for (std::size_t i = 0; i < e->params().size(); ++i)
    if (e->params()[i].name == name) return e->values[i];
  return std::nullopt;
}

Status PtfLibrary::set_value(const std::string& name, const ParamValue& value) {
  if (current_ < 0) return fail(name, "no user PTF selected");
  PtfEntry& e = entries_[std::size_t(current_)];
  for (std::size_t i = 0; i < e.params().size(); ++i) {
    if (e.params()[i].name != name) continue;
    WIFIXR_TRY(check_param_value(e.params()[i], value));
    e.values[i] = value;
    values_dirty_ = true;
    save_if_due();
    return Ok{};
  }
  return fail(e.name, "no parameter `" + name + "`");
}

Status PtfLibrary::set_value_text(const std::string& name, const std::string& text) {
  const auto* e = current();
  if (!e) return fail(name, "no user PTF selected");
  for (const auto& d : e->params())
    if (d.name == name) {
      auto v = parse_param_value(d, text);
      if (!v.ok()) return fail(e->name, v.error().reason);
      return set_value(name, *v);
    }
  return fail(e->name, "no parameter `" + name + "`");
}

void PtfLibrary::write_params(PtfParams& params) const {
  if (const auto* e = current(); e && e->good) write_user_params(params, e->params(), e->values);
}

std::string PtfLibrary::last_error() const {
  return current() ? current()->error : std::string();
}

}  // namespace wifixr::ptf
