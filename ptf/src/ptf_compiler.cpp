// @brief PtfCompiler: splice, glslang library compile, message mapping, memory + disk SPIR-V cache.
#include "ptf/ptf_compiler.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/panic.hpp"
#include "common/read_file.hpp"

namespace wifixr::ptf {
namespace {

constexpr const char* kCompilerIdentity = "glslang-12 vulkan1.1 spv1.3 fragment v1";

std::string line_name(const std::string& file_name) {
  std::string n = std::filesystem::path(file_name).filename().string();
  std::string out;
  for (char c : n)
    if (c != '"' && c != '\\' && c != '\n') out += c;
  return out.empty() ? "user.ptf.glsl" : out;
}

// `text` is `name` from its line `first_line` on; includes become #line-bracketed copies.
std::string expand_includes(const std::string& name, const std::string& text,
                            const std::vector<EmbeddedText>& files, int first_line, int depth) {
  WIFIXR_ASSERT(depth < 16);
  static const std::regex inc(R"re(^\s*#\s*include\s+"([^"]+)"\s*$)re");
  std::istringstream in(text);
  std::string line, out;
  int n = first_line - 1;
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (std::regex_match(line, m, inc)) {
      const EmbeddedText* found = nullptr;
      for (const auto& f : files)
        if (m.str(1) == f.name) found = &f;
      WIFIXR_ASSERT(found != nullptr);  // the host's includes are ours, embedded at build time
      out += "#line 1 \"" + std::string(found->name) + "\"\n";
      out += expand_includes(found->name, found->text, files, 1, depth + 1);
      out += "#line " + std::to_string(n + 1) + " \"" + name + "\"\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

std::string fnv1a_hex(const std::string& a, const std::string& b) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mixin = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;  // separator
  };
  mixin(a);
  mixin(b);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void init_glslang() {
  static std::once_flag once;
  std::call_once(once, [] {
    glslang::InitializeProcess();
    std::atexit([] { glslang::FinalizeProcess(); });  // frees glslang's symbol tables (no leak reports)
  });
}

// glslang's log ("ERROR: name:line: text") as our messages; the user's file shown by its path.
Error map_messages(const std::string& log, const PtfSource& src, const std::string& user_line_name) {
  static const std::regex msg(R"(^(ERROR|WARNING): ([^:]+):(\d+): (.*)$)");
  std::istringstream in(log);
  std::string line;
  Error err;
  bool first = true;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, msg) || m.str(1) != "ERROR") continue;
    std::string text = m.str(4);
    if (text.rfind("'' :", 0) == 0) text = text.substr(4);  // glslang's empty token
    text = std::regex_replace(text, std::regex(R"(^\s+|\s+$)"), "");
    if (text == "compilation terminated") continue;
    const std::string file = m.str(2) == user_line_name ? src.file_name : m.str(2) + " (spliced host shader)";
    const std::string at = file + ":" + m.str(3);
    if (first) {
      err.where = at;
      err.reason = text;
      first = false;
    } else {
      err.reason += "\n" + at + ": " + text;
    }
  }
  if (first) {
    err.where = src.file_name;
    err.reason = "glslang failed: " + log;
  }
  return err;
}

std::shared_ptr<const std::vector<std::uint32_t>> read_spirv(const std::filesystem::path& path) {
  const auto read = read_file(path, "SPIR-V cache file", kMaxLargeFileBytes);
  if (!read) return nullptr;
  const std::string& bytes = *read;
  if (bytes.size() < 20 || bytes.size() % 4 != 0) return nullptr;
  auto words = std::make_shared<std::vector<std::uint32_t>>(bytes.size() / 4);
  std::memcpy(words->data(), bytes.data(), bytes.size());
  if ((*words)[0] != 0x07230203u) return nullptr;
  return words;
}

}  // namespace

const char* cache_hit_name(CacheHit hit) {
  switch (hit) {
    case CacheHit::kNone:
      return "compiled";
    case CacheHit::kMemory:
      return "memory cache";
    case CacheHit::kDisk:
      return "disk cache";
  }
  return "?";
}

std::filesystem::path PtfCompiler::default_cache_dir() {
  if (const char* e = std::getenv("WIFIXR_PTF_CACHE"); e && *e) return e;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "wifixr" / "ptf";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "wifixr" / "ptf";
  return {};
}

PtfCompiler::PtfCompiler(HostShader host, std::filesystem::path cache_dir)
    : host_(std::move(host)), cache_dir_(std::move(cache_dir)) {
  const auto nl = host_.main_text.find('\n');
  WIFIXR_ASSERT(host_.main_text.rfind("#version", 0) == 0 && nl != std::string::npos);
  version_line_ = host_.main_text.substr(0, nl + 1);
  const std::string body =
      expand_includes(host_.main_name, host_.main_text.substr(nl + 1), host_.includes, 2, 0);
  host_body_ = "#line 2 \"" + host_.main_name + "\"\n" + body;
}

std::string PtfCompiler::splice(const PtfSource& source) const {
  std::string s = version_line_;
  s += "#extension GL_GOOGLE_cpp_style_line_directive : require\n";
  s += "#define PTF_USER 1\n";
  if (source.march == MarchHint::kEverySample) s += "#define PTF_EVERY_SAMPLE true\n";
  static const std::regex reads_confidence(R"(\.\s*confidence\b)");
  if (std::regex_search(source.text, reads_confidence)) s += "#define PTF_NEEDS_CONFIDENCE true\n";
  s += host_body_;
  s += "#line 1 \"wifixr_ptf_parameters\"\n";
  s += param_prelude(source.params);
  s += "#line 1 \"" + line_name(source.file_name) + "\"\n";
  s += guard_loops(source.text);  // every loop also spends the per-fragment budget
  if (s.empty() || s.back() != '\n') s += "\n";
  s += "#line 1 \"wifixr_ptf_entry\"\n";
  s += "PtfOutput ptf_user_entry(PtfSample s) {\n  ptf_load_user_params();\n  return ptf_user(s);\n}\n";
  return s;
}

Result<CompiledPtf> PtfCompiler::compile(const PtfSource& source) {
  const auto t0 = std::chrono::steady_clock::now();
  CompiledPtf out;
  out.source = source;
  const std::string text = splice(source);
  out.key = fnv1a_hex(text, kCompilerIdentity);
  const auto done = [&](CacheHit hit) {
    out.cache = hit;
    out.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return std::move(out);
  };
  if (auto it = memory_.find(out.key); it != memory_.end()) {
    out.spirv = it->second;
    return done(CacheHit::kMemory);
  }
  const std::filesystem::path disk =
      cache_dir_.empty() ? std::filesystem::path{} : cache_dir_ / (out.key + ".spv");
  if (!disk.empty()) {
    if (auto words = read_spirv(disk)) {
      memory_[out.key] = words;
      out.spirv = std::move(words);
      return done(CacheHit::kDisk);
    }
  }

  init_glslang();
  glslang::TShader shader(EShLangFragment);
  const char* str = text.c_str();
  const int len = int(text.size());
  shader.setStringsWithLengths(&str, &len, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangFragment, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  shader.setEntryPoint("main");
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  const std::string user_name = line_name(source.file_name);
  if (!shader.parse(GetDefaultResources(), 450, false, messages))
    return map_messages(std::string(shader.getInfoLog()), source, user_name);
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) return map_messages(std::string(program.getInfoLog()), source, user_name);
  auto words = std::make_shared<std::vector<std::uint32_t>>();
  glslang::SpvOptions options;
  options.validate = true;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(EShLangFragment), *words, &logger, &options);
  if (words->empty()) return fail(source.file_name, "SPIR-V generation failed: " + logger.getAllMessages());
  memory_[out.key] = words;
  if (!disk.empty()) {
    // A cache that cannot be written only costs the next run a compile.
    (void)write_file_atomic(disk, std::as_bytes(std::span(words->data(), words->size())));
  }
  out.spirv = std::move(words);
  return done(CacheHit::kNone);
}

}  // namespace wifixr::ptf
