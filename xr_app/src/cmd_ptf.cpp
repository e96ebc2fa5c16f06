// @brief `wifixr ptf check FILE`: compiles a user PTF and prints its errors, or its doc, march and
// parameters.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "ptf/ptf_compiler.hpp"
#include "ptf/ptf_source.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::app {
namespace {

struct PtfArgs {
  std::string file;
  bool dump = false;
  bool no_cache = false;
};

int run_check(const PtfArgs& a) {
  auto source = ptf::load_ptf_source(a.file);
  if (!source.ok()) {
    std::cerr << source.error().message() << "\n";
    return kExitFailure;
  }
  ptf::PtfCompiler compiler(render::volume_ptf_host(),
                            a.no_cache ? std::filesystem::path{} : ptf::PtfCompiler::default_cache_dir());
  if (a.dump) std::cout << compiler.splice(*source);
  auto compiled = compiler.compile(*source);
  if (!compiled.ok()) {
    std::cerr << compiled.error().message() << "\n";
    return kExitFailure;
  }
  std::cout << a.file << ": ok (" << ptf::cache_hit_name(compiled->cache) << ", "
            << compiled->spirv->size() * 4 << " bytes SPIR-V, " << int(compiled->milliseconds + 0.5)
            << " ms)\n";
  if (!source->doc.empty()) std::cout << "  " << source->doc << "\n";
  std::cout << "  march: " << (source->march == ptf::MarchHint::kEverySample ? "every_sample" : "band")
            << "\n";
  std::cout << "  parameters:" << (source->params.empty() ? " none" : "") << "\n";
  for (const auto& d : source->params) {
    std::cout << "    " << ptf::param_type_name(d.type) << " " << d.name << " = "
              << ptf::format_param_value(d, d.default_value);
    if (d.type == ptf::ParamType::kFloat || d.type == ptf::ParamType::kInt)
      std::cout << " [" << ptf::format_param_value(d, {glm::vec3(d.min)}) << ", "
                << ptf::format_param_value(d, {glm::vec3(d.max)}) << "]";
    std::cout << "\n";
  }
  return kExitOk;
}

const CommandRegistrar kPtf{CommandSpec{
    "ptf", "User PTFs (docs/PTF_GUIDE.md): `ptf check FILE` compiles one and prints errors or its parameters",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<PtfArgs>();
      sub.require_subcommand(1);
      CLI::App* check =
          sub.add_subcommand("check", "Compile a PTF file; print its errors (user-file lines) or parameters");
      check->add_option("file", args->file, "PTF file (*.ptf.glsl)")->required();
      check->add_flag("--dump", args->dump, "Also print the spliced shader source");
      check->add_flag("--no-cache", args->no_cache, "Do not read or write the on-disk SPIR-V cache");
      return [args] { return run_check(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
