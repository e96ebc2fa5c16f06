// @brief Run-time PTF compiles with the glslang library: examples, user-file error lines, caches.
#include <gtest/gtest.h>

#include "guard_bypass_sources.hpp"
#include "ptf/ptf_compiler.hpp"
#include "ptf_test_files.hpp"
#include "render/volume_renderer.hpp"

using namespace wifixr;

namespace {

ptf::PtfSource source(const std::string& name, const std::string& text) {
  auto s = ptf::parse_ptf_source(name, text);
  EXPECT_TRUE(s.ok()) << s.error().message();
  return s.ok() ? std::move(s).value() : ptf::PtfSource{};
}

// A small valid PTF whose line 6 can be replaced by a broken one.
std::string with_line6(const std::string& line6) {
  return "// Test PTF.\n"                                // 1
         "// @param float gain = 1 [0, 2]\n"             // 2
         "\n"                                            // 3
         "PtfOutput ptf_user(PtfSample s) {\n"           // 4
         "  PtfOutput o = PtfOutput(vec3(0.0), 0.0);\n"  // 5
         + line6 +
         "\n"             // 6
         "  return o;\n"  // 7
         "}\n";
}

}  // namespace

TEST(PtfCompiler, EveryShippedExampleCompilesToSpirv) {
  test::TempFolder cache("ptf-cache-examples");
  ptf::PtfCompiler compiler(render::volume_ptf_host(), cache.path);
  for (const auto& name : test::example_names()) {
    const auto path = test::examples_dir() / (name + ".ptf.glsl");
    auto src = ptf::load_ptf_source(path.string());
    ASSERT_TRUE(src.ok()) << src.error().message();
    EXPECT_FALSE(src->doc.empty()) << name << ": every example documents itself in its first comment";
    auto c = compiler.compile(*src);
    ASSERT_TRUE(c.ok()) << name << ": " << c.error().message();
    ASSERT_GT(c->spirv->size(), 100u);
    EXPECT_EQ((*c->spirv)[0], 0x07230203u) << "SPIR-V magic";
    EXPECT_EQ(c->cache, ptf::CacheHit::kNone);
  }
}

TEST(PtfCompiler, SyntaxErrorReportsTheUserFileLine) {
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  auto c = compiler.compile(source("/some/dir/broken.ptf.glsl", with_line6("  o.opacity = 0.5 *;")));
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().where, "/some/dir/broken.ptf.glsl:6") << c.error().message();
  EXPECT_NE(c.error().reason.find("syntax error"), std::string::npos) << c.error().message();
}

TEST(PtfCompiler, TypeErrorReportsTheUserFileLine) {
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  auto c = compiler.compile(source("typed.ptf.glsl", with_line6("  o.opacity = vec3(gain);")));
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().where, "typed.ptf.glsl:6") << c.error().message();
  EXPECT_NE(c.error().reason.find("cannot convert"), std::string::npos) << c.error().message();
}

TEST(PtfCompiler, UndeclaredNameAndBadHelperCallReportTheirLines) {
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  auto c = compiler.compile(source("u.ptf.glsl", with_line6("  o.opacity = threshold;")));
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().where, "u.ptf.glsl:6") << c.error().message();
  EXPECT_NE(c.error().reason.find("undeclared identifier"), std::string::npos) << c.error().message();
  auto h = compiler.compile(source("h.ptf.glsl", with_line6("  o.opacity = ptf_band_weight(s);")));
  ASSERT_FALSE(h.ok());
  EXPECT_EQ(h.error().where, "h.ptf.glsl:6") << h.error().message();
}

TEST(PtfCompiler, ParameterNamedLikeABlockMemberKeepsTheMemberUsable) {
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  const std::string text =
      "// @param float threshold_dbm = -67 [-100, -30]\n"
      "PtfOutput ptf_user(PtfSample s) {\n"
      "  return PtfOutput(vec3(1.0), s.value_dbm[0] > threshold_dbm && s.value_dbm[0] > ptf.threshold_dbm ? "
      "0.5 : 0.0);\n"
      "}\n";
  auto c = compiler.compile(source("m.ptf.glsl", text));
  EXPECT_TRUE(c.ok()) << c.error().message();
}

TEST(PtfCompiler, ParametersAreUsableByName) {
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  auto c = compiler.compile(source("p.ptf.glsl", with_line6("  o.opacity = gain * 0.5;")));
  ASSERT_TRUE(c.ok()) << c.error().message();
  const std::string spliced = compiler.splice(source("p.ptf.glsl", with_line6("  o.opacity = gain * 0.5;")));
  EXPECT_NE(spliced.find("gain = ptf.user[0].x;"), std::string::npos);
  EXPECT_NE(spliced.find("#line 1 \"p.ptf.glsl\""), std::string::npos);
}

TEST(PtfCompiler, MemoryCacheThenDiskCacheOnTheSecondRun) {
  test::TempFolder cache("ptf-cache-hits");
  const auto src = source("cached.ptf.glsl", with_line6("  o.opacity = gain;"));
  std::shared_ptr<const std::vector<std::uint32_t>> first;
  {
    ptf::PtfCompiler run1(render::volume_ptf_host(), cache.path);
    auto a = run1.compile(src);
    ASSERT_TRUE(a.ok()) << a.error().message();
    EXPECT_EQ(a->cache, ptf::CacheHit::kNone);
    EXPECT_TRUE(std::filesystem::exists(cache.path / (a->key + ".spv")));
    auto b = run1.compile(src);
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->cache, ptf::CacheHit::kMemory);
    first = a->spirv;
  }
  // A second run (a new compiler, as a new process would have) finds it on disk.
  ptf::PtfCompiler run2(render::volume_ptf_host(), cache.path);
  auto c = run2.compile(src);
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->cache, ptf::CacheHit::kDisk);
  EXPECT_EQ(*c->spirv, *first);
  // Any change to the text is a different key.
  auto d = run2.compile(source("cached.ptf.glsl", with_line6("  o.opacity = gain * 0.25;")));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->cache, ptf::CacheHit::kNone);
  EXPECT_NE(d->key, c->key);
}

TEST(PtfCompiler, CorruptDiskCacheEntryIsRecompiled) {
  test::TempFolder cache("ptf-cache-corrupt");
  const auto src = source("c.ptf.glsl", with_line6("  o.opacity = gain;"));
  std::string key;
  {
    ptf::PtfCompiler run1(render::volume_ptf_host(), cache.path);
    auto a = run1.compile(src);
    ASSERT_TRUE(a.ok());
    key = a->key;
  }
  test::write_text(cache.path / (key + ".spv"), "not spir-v at all");
  ptf::PtfCompiler run2(render::volume_ptf_host(), cache.path);
  auto b = run2.compile(src);
  ASSERT_TRUE(b.ok()) << b.error().message();
  EXPECT_EQ(b->cache, ptf::CacheHit::kNone);
  EXPECT_EQ(test::read_text(cache.path / (key + ".spv")).substr(0, 4), std::string("\x03\x02\x23\x07", 4));
}

// Issue 22, item 15: the guard's known bypasses compile with the loop budget in place.
TEST(PtfCompiler, GuardBypassesCompileWithTheLoopBudget) {
  ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
  for (const char* text : {ptf::test::kNested, ptf::test::kInoutReset}) {
    auto src = source("bypass.ptf.glsl", text);
    const std::string spliced = compiler.splice(src);
    EXPECT_NE(spliced.find("&& ptf_loop_tick_()"), std::string::npos);
    auto c = compiler.compile(src);
    ASSERT_TRUE(c.ok()) << c.error().message();
    EXPECT_EQ((*c->spirv)[0], 0x07230203u);
  }
}
