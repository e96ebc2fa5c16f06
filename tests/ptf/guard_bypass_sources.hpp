// @brief The two bypasses of the PTF loop guard's syntactic check found in issue 22 (item 15):
// both pass the check, so the spliced and compiled text must bound them. Shared by the source
// tests (the guard's splice) and the compiler tests (glslang compiles the bounded text).
#pragma once

namespace wifixr::ptf::test {

/// A loop whose counter a function resets through an `inout` parameter.
inline constexpr const char* kInoutReset =
    "void reset(inout int k) { k = 0; }\n"
    "PtfOutput ptf_user(PtfSample s) {\n"
    "  float a = 0.0;\n"
    "  for (int i = 0; i < 4; ++i) { a += 0.1; reset(i); }\n"
    "  return PtfOutput(vec3(a), 0.5);\n"
    "}\n";

/// Three nested loops of 1024 (each bounded alone, 2^30 together), in several spellings.
inline constexpr const char* kNested =
    "PtfOutput ptf_user(PtfSample s) {\n"
    "  float a = 0.0;\n"
    "  for (int i = 0; i < 1024; ++i)\n"
    "    for (int j = 0; j < 1024; j++) {\n"
    "      for (int k = 0; k <= 1024; k += 1) a += 1e-9; // for (comment) is not a loop\n"
    "    }\n"
    "  return PtfOutput(vec3(a), 0.5);\n"
    "}\n";

}  // namespace wifixr::ptf::test
