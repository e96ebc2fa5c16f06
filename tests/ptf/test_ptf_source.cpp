// @brief User PTF files: parameter declarations, slots and macros, @march, the termination guard.
#include <gtest/gtest.h>

#include "guard_bypass_sources.hpp"
#include "ptf/ptf_source.hpp"

using namespace wifixr;

namespace {

const char* kEntry = "PtfOutput ptf_user(PtfSample s) { return PtfOutput(vec3(0.0), 0.0); }\n";

Result<ptf::PtfSource> parse(const std::string& head, const std::string& body = kEntry) {
  return ptf::parse_ptf_source("t.ptf.glsl", head + body);
}

}  // namespace

TEST(PtfSource, ParsesEveryParameterTypeWithSlotsAndDoc) {
  auto src = parse(
      "// Highlights the design target.\n"
      "// Second doc line.\n"
      "// @param float threshold_dbm = -67 [-100, -30]\n"
      "// @param int count = 2 [1, 8]\n"
      "// @param bool fade = true\n"
      "// @param color tint = (1, 0.2, 0.1)\n"
      "// @param float gain = 0.5 [0, 1]\n");
  ASSERT_TRUE(src.ok()) << src.error().message();
  EXPECT_EQ(src->doc, "Highlights the design target. Second doc line.");
  EXPECT_EQ(src->march, ptf::MarchHint::kBand);
  ASSERT_EQ(src->params.size(), 5u);
  const auto& p = src->params;
  EXPECT_EQ(p[0].name, "threshold_dbm");
  EXPECT_FLOAT_EQ(p[0].default_value.v.x, -67.0f);
  EXPECT_FLOAT_EQ(p[0].min, -100.0f);
  EXPECT_FLOAT_EQ(p[0].max, -30.0f);
  EXPECT_EQ(p[0].line, 3);
  EXPECT_EQ(p[1].type, ptf::ParamType::kInt);
  EXPECT_EQ(p[2].type, ptf::ParamType::kBool);
  EXPECT_FLOAT_EQ(p[2].default_value.v.x, 1.0f);
  EXPECT_EQ(p[3].type, ptf::ParamType::kColor);
  EXPECT_FLOAT_EQ(p[3].default_value.v.y, 0.2f);
  // Scalars pack; a colour takes a whole vec4; the next scalar follows it.
  EXPECT_EQ(p[0].slot, 0);
  EXPECT_EQ(p[1].slot, 1);
  EXPECT_EQ(p[2].slot, 2);
  EXPECT_EQ(p[3].slot, 4);
  EXPECT_EQ(p[4].slot, 8);

  const std::string prelude = ptf::param_prelude(src->params);
  EXPECT_NE(prelude.find("float threshold_dbm;"), std::string::npos) << prelude;
  EXPECT_NE(prelude.find("threshold_dbm = ptf.user[0].x;"), std::string::npos) << prelude;
  EXPECT_NE(prelude.find("count = int(ptf.user[0].y);"), std::string::npos) << prelude;
  EXPECT_NE(prelude.find("fade = ptf.user[0].z != 0.0;"), std::string::npos) << prelude;
  EXPECT_NE(prelude.find("vec3 tint;"), std::string::npos) << prelude;
  EXPECT_NE(prelude.find("tint = ptf.user[1].xyz;"), std::string::npos) << prelude;

  ptf::PtfParams params;
  std::vector<ptf::ParamValue> values;
  for (const auto& d : p) values.push_back(d.default_value);
  ptf::write_user_params(params, p, values);
  EXPECT_FLOAT_EQ(params.user[0].x, -67.0f);
  EXPECT_FLOAT_EQ(params.user[0].y, 2.0f);
  EXPECT_FLOAT_EQ(params.user[0].z, 1.0f);
  EXPECT_FLOAT_EQ(params.user[1].x, 1.0f);
  EXPECT_FLOAT_EQ(params.user[1].z, 0.1f);
  EXPECT_FLOAT_EQ(params.user[2].x, 0.5f);
}

TEST(PtfSource, MarchDeclaration) {
  auto src = parse("// @march every_sample\n");
  ASSERT_TRUE(src.ok()) << src.error().message();
  EXPECT_EQ(src->march, ptf::MarchHint::kEverySample);
  auto bad = parse("// @march sometimes\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "t.ptf.glsl:1");
}

TEST(PtfSource, BadParameterDeclarationsNameTheLineAndReason) {
  struct Case {
    std::string text, reason_part;
  };
  const Case cases[] = {
      {"// @param double x = 1 [0, 2]\n", "unknown parameter type"},
      {"// @param float x = 1\n", "expected `= DEFAULT [MIN, MAX]`"},
      {"// @param float x = 3 [0, 2]\n", "outside its range"},
      {"// @param float x = 1 [2, 0]\n", "minimum must be below"},
      {"// @param int x = 1.5 [0, 2]\n", "whole number"},
      {"// @param bool x = maybe\n", "expected true or false"},
      {"// @param color x = (1, 2, 0)\n", "[0, 1]"},
      {"// @param color x = red\n", "expected a colour"},
      {"// @param float float = 1 [0, 2]\n", "cannot name a parameter"},
      {"// @param float ptf_x = 1 [0, 2]\n", "cannot name a parameter"},
      {"// @param float x = 1 [0, 2]\n// @param bool x = true\n", "declared twice"},
      {"// @parm float x = 1 [0, 2]\n", "unknown declaration"},
  };
  for (const auto& c : cases) {
    auto src = parse("\n" + c.text);
    ASSERT_FALSE(src.ok()) << c.text;
    EXPECT_EQ(src.error().where.rfind("t.ptf.glsl:", 0), 0u) << src.error().message();
    EXPECT_NE(src.error().where, "t.ptf.glsl:1") << "line 1 is blank: " << src.error().message();
    EXPECT_NE(src.error().reason.find(c.reason_part), std::string::npos)
        << c.text << " -> " << src.error().message();
  }
}

TEST(PtfSource, TooManyParametersRefused) {
  std::string head;
  for (int i = 0; i < 17; ++i) head += "// @param color c" + std::to_string(i) + " = (1, 1, 1)\n";
  auto src = parse(head);
  ASSERT_FALSE(src.ok());
  EXPECT_EQ(src.error().where, "t.ptf.glsl:17");
  EXPECT_NE(src.error().reason.find("too many"), std::string::npos);
}

TEST(PtfSource, GuardRejectsUnboundedLoopsAtTheirLine) {
  const std::string pre = "PtfOutput ptf_user(PtfSample s) {\n  float x = 0.0;\n";
  const std::string post = "  return PtfOutput(vec3(x), 0.0);\n}\n";
  struct Case {
    std::string loop, reason_part;
  };
  const Case bad[] = {
      {"  while (x < 1.0) x += 0.1;\n", "`while` loops are not allowed"},
      {"  do { x += 0.1; } while (x < 1.0);\n", "loops are not allowed"},
      {"  for (;;) x += 1.0;\n", "unbounded loop"},
      {"  for (int i = 0; i < n; ++i) x += 1.0;\n", "loop bound `n`"},
      {"  for (int i = 0; i < 100000; ++i) x += 1.0;\n", "loop bound `100000`"},
      {"  for (int i = 0; i < 8; ++i) { x += 1.0; i -= 1; }\n", "assigned inside its loop"},
      {"  for (int i = 0; j < 8; ++i) x += 1.0;\n", "must use the loop variable"},
  };
  for (const auto& c : bad) {
    auto src = ptf::parse_ptf_source("t.ptf.glsl", pre + c.loop + post);
    ASSERT_FALSE(src.ok()) << c.loop;
    EXPECT_EQ(src.error().where, "t.ptf.glsl:3") << c.loop << " -> " << src.error().message();
    EXPECT_NE(src.error().reason.find(c.reason_part), std::string::npos)
        << c.loop << " -> " << src.error().message();
  }
  const std::string good[] = {
      "  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) x += 1.0;\n",
      "  for (int i = 2; i <= 16; i++) { x += float(i); }\n",
      "  for (int k = 0; k < 1024; k += 1) { for (int j = 0; j < 4; ++j) x += 1.0; }\n",
      "  // while (true) in a comment is fine\n  /* do { } */\n",
  };
  for (const auto& g : good) {
    auto src = ptf::parse_ptf_source("t.ptf.glsl", pre + g + post);
    EXPECT_TRUE(src.ok()) << g << " -> " << src.error().message();
  }
}

TEST(PtfSource, MissingEntryPointRefused) {
  auto src = ptf::parse_ptf_source("t.ptf.glsl",
                                   "PtfOutput shade(PtfSample s) { return PtfOutput(vec3(0), 0.0); }\n");
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().reason.find("ptf_user"), std::string::npos);
}

TEST(PtfSource, ValuesParseAndRangeCheck) {
  auto src = parse("// @param float t = -67 [-100, -30]\n// @param color c = (0, 0, 0)\n");
  ASSERT_TRUE(src.ok());
  const auto& t = src->params[0];
  auto v = ptf::parse_param_value(t, "-70.5");
  ASSERT_TRUE(v.ok());
  EXPECT_FLOAT_EQ(v->v.x, -70.5f);
  EXPECT_FALSE(ptf::parse_param_value(t, "-20").ok());
  EXPECT_FALSE(ptf::parse_param_value(t, "-70x").ok());
  EXPECT_FALSE(ptf::parse_param_value(t, "nan").ok());
  auto c = ptf::parse_param_value(src->params[1], "0.5,0.25,1");
  ASSERT_TRUE(c.ok());
  EXPECT_FLOAT_EQ(c->v.y, 0.25f);
  EXPECT_EQ(ptf::format_param_value(src->params[1], *c), "(0.5, 0.25, 1)");
}

namespace {

using wifixr::ptf::test::kInoutReset;
using wifixr::ptf::test::kNested;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(PtfSource, KnownGuardBypassesPassTheCheckButEveryLoopSpendsTheBudget) {
  for (auto [text, loops] : {std::pair{kInoutReset, 1}, std::pair{kNested, 3}}) {
    auto src = ptf::parse_ptf_source("bypass.ptf.glsl", text);
    ASSERT_TRUE(src.ok()) << src.error().message();
    const std::string guarded = ptf::guard_loops(src->text);
    EXPECT_EQ(count(guarded, "ptf_loop_tick_()"), std::size_t(loops)) << guarded;  // not the comment's
    EXPECT_EQ(count(guarded, "\n"), count(text, "\n")) << "line numbers must stay the user's";
  }
  const std::string guarded = ptf::guard_loops(kInoutReset);
  EXPECT_NE(guarded.find("for (int i = 0; (i < 4) && ptf_loop_tick_(); ++i)"), std::string::npos) << guarded;
  const std::string prelude = ptf::param_prelude({});
  EXPECT_NE(prelude.find("int ptf_loop_budget_ = " + std::to_string(ptf::kLoopBudget) + ";"),
            std::string::npos);
  EXPECT_NE(prelude.find("bool ptf_loop_tick_()"), std::string::npos);
}

TEST(PtfSource, TheBudgetsNamesAreReserved) {
  auto src = parse("",
                   "PtfOutput ptf_user(PtfSample s) {\n  ptf_loop_budget_ = 65536;\n  return "
                   "PtfOutput(vec3(0.0), 0.0);\n}\n");
  ASSERT_FALSE(src.ok());
  EXPECT_EQ(src.error().where, "t.ptf.glsl:2");
  EXPECT_NE(src.error().reason.find("reserved for the loop budget"), std::string::npos)
      << src.error().message();
}
