/// @brief A user PTF file: GLSL defining `PtfOutput ptf_user(PtfSample s)` plus comment declarations.
///
/// Declarations (one per comment line, anywhere in the file; see docs/PTF_GUIDE.md):
///   `// @param float threshold_dbm = -67 [-100, -30]`   float with default and [min, max]
///   `// @param int min_count = 2 [1, 8]`                  int (stored exactly as a float slot)
///   `// @param bool fade = true`                          bool
///   `// @param color highlight = (1, 0.2, 0.1)`           linear RGB in [0, 1] (a vec3)
///   `// @march every_sample`   the PTF shows things away from the iso band: the renderer uses the
///                              uniform reference march and evaluates the PTF at *every* step
///                              (no band test, no space skipping). Default: `@march band`.
/// The file's leading comment lines (before any code or declaration) are its one-comment doc.
///
/// Parameters live in PtfParams::user (kUserScalars floats, std140 vec4s): float/int/bool take one
/// scalar, a colour takes one whole vec4. In GLSL each parameter is a global of its type loaded
/// from its slot before every ptf_user call, so a value change is a uniform write (no recompile,
/// no pipeline rebuild).
///
/// Termination guard: `while` and `do` loops are rejected; a `for` loop must read
/// `for (int i = A; i < N; ++i)` (or `<=`, `i++`, `i += 1`) with N an integer literal ≤ 1024 or
/// PTF_MAX_NETWORKS / PTF_MAX_CHANNELS, and the loop variable may not be assigned in its body.
/// (The march also caps samples per ray.) GLSL itself forbids recursion.
/// That check is syntactic and can be bypassed (a loop variable reset through an `inout`
/// parameter, three nested 1024-iteration loops), so the compiled text also carries a work
/// budget: guard_loops() makes every loop condition also spend one tick of a per-pixel counter
/// (kLoopBudget ticks in all, over every ptf_user call of one fragment); once spent, every loop
/// of the user's code ends at its next test. A PTF that needs more work is cut short, never hangs.
#pragma once

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "ptf/ptf_params.hpp"

namespace wifixr::ptf {

inline constexpr int kUserScalars = kUserVec4s * 4;  ///< float slots in PtfParams::user
inline constexpr int kMaxForBound = 1024;            ///< largest literal `for` bound accepted
/// Loop iterations of user code per fragment (all samples of one ray together); see guard_loops().
inline constexpr int kLoopBudget = 65536;

enum class ParamType { kFloat, kInt, kBool, kColor };
const char* param_type_name(ParamType type);

/// A parameter value; `v.x` carries float/int/bool (int exact, bool 0/1), colours use xyz.
struct ParamValue {
  glm::vec3 v{0.0f};
};

struct ParamDecl {
  std::string name;
  ParamType type = ParamType::kFloat;
  ParamValue default_value;
  float min = 0.0f, max = 1.0f;  ///< float/int range (inclusive); colours: components in [0, 1]
  int slot = 0;                  ///< first scalar in PtfParams::user (colours: a multiple of 4)
  int line = 0;                  ///< declaring line of the user's file (1-based)
};

enum class MarchHint { kBand, kEverySample };

/// A parsed (not yet compiled) PTF file.
struct PtfSource {
  std::string file_name;  ///< as shown in messages (path or name)
  std::string text;       ///< the user's GLSL, unchanged
  std::string doc;        ///< leading comment, without the `//`
  std::vector<ParamDecl> params;
  MarchHint march = MarchHint::kBand;
};

/// Parses declarations and applies the termination guard. Errors read "file:line: reason".
Result<PtfSource> parse_ptf_source(std::string file_name, std::string text);

/// Reads and parses a file; errors name the path.
Result<PtfSource> load_ptf_source(const std::string& path);

/// `value` as text a user would type ("-67", "true", "(1, 0.2, 0.1)").
std::string format_param_value(const ParamDecl& decl, const ParamValue& value);
/// Parses `text` for `decl` (same syntax as a declaration's default) and checks its range.
Result<ParamValue> parse_param_value(const ParamDecl& decl, const std::string& text);
/// Range check for a value set by a panel or a saved file.
Status check_param_value(const ParamDecl& decl, const ParamValue& value);

/// Writes `values` (one per decl, same order) into params.user.
void write_user_params(PtfParams& params, const std::vector<ParamDecl>& decls,
                       const std::vector<ParamValue>& values);

/// `text` (a source that passed parse_ptf_source) with every `for` condition `C` rewritten as
/// `(C) && ptf_loop_tick_()`, on the same lines (no line breaks added, so compiler messages keep
/// the user's line numbers). ptf_loop_tick_() and its counter come from param_prelude().
std::string guard_loops(const std::string& text);

/// GLSL spliced before the user's text: one global per parameter (`float threshold_dbm;`) and
/// `void ptf_load_user_params()` that loads them from their slots (run before each ptf_user call),
/// and the loop budget: `int ptf_loop_budget_` (a global initialised to kLoopBudget once per
/// fragment) and `bool ptf_loop_tick_()`.
std::string param_prelude(const std::vector<ParamDecl>& decls);

}  // namespace wifixr::ptf
