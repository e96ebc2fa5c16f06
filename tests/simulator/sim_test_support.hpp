/// @brief Shared fixture for the simulator tests: resets the WIFIXR_SIM_* configuration per test
/// and fails a test on any Vulkan validation message or unexpected OpenXR core-validation report.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#include "xr_test_client.hpp"

namespace wifixr::test {

#define XR_OK(expr)                                                                   \
  do {                                                                                \
    XrResult r__ = (expr);                                                            \
    ASSERT_EQ(r__, XR_SUCCESS) << #expr << " -> " << xr_result_name(c->instance, r__) \
                               << (c->failure.empty() ? "" : " at " + c->failure);    \
  } while (0)

class SimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* v :
         {"WIFIXR_SIM_CONFIG", "WIFIXR_SIM_CAPTURE_DIR", "WIFIXR_SIM_CAPTURE_EVERY",
          "WIFIXR_SIM_CAPTURE_FRAMES", "WIFIXR_SIM_PATH_FILE", "WIFIXR_SIM_EXIT_AFTER_FRAMES",
          "WIFIXR_SIM_EXIT_AFTER_S", "WIFIXR_SIM_LOSE_AFTER_FRAMES", "WIFIXR_SIM_SCRIPT_TIMING",
          "WIFIXR_SIM_IPD_M", "WIFIXR_SIM_LEFT_FOV_DEG", "WIFIXR_SIM_RIGHT_FOV_DEG", "WIFIXR_SIM_REFRESH_HZ",
          "WIFIXR_SIM_INTERACTION_PROFILE", "WIFIXR_SIM_MODE"})
      ::unsetenv(v);
    // Small eyes keep lavapipe fast; frames as fast as possible (no sleeping in tests).
    set_env("WIFIXR_SIM_EYE_WIDTH_PX", "64");
    set_env("WIFIXR_SIM_EYE_HEIGHT_PX", "48");
    set_env("WIFIXR_SIM_PACING", "fast");
    collect_layer_reports();  // drop what an earlier test in this process left
    vk_validation_log().clear();
    xr_validation_log().clear();
    c = std::make_unique<XrClient>();
  }

  void TearDown() override {
    c.reset();  // destruction is validated too
    collect_layer_reports();
    EXPECT_TRUE(vk_validation_log().empty())
        << vk_validation_log().size() << " Vulkan validation message(s), first: "
        << (vk_validation_log().empty() ? "" : vk_validation_log().front());
    if (!misuse_expected_) {
      EXPECT_TRUE(xr_validation_log().empty())
          << xr_validation_log().size() << " OpenXR core validation report(s), first: "
          << (xr_validation_log().empty() ? "" : xr_validation_log().front());
    }
  }

  /// Instance + Vulkan + session, with the client's eye swapchains and LOCAL space.
  void make_session(XrClient::Options o = {}) {
    ASSERT_EQ(c->create_instance(o), XR_SUCCESS) << c->failure;
    ASSERT_EQ(c->create_vulkan(), XR_SUCCESS) << c->failure;
    ASSERT_EQ(c->create_session(), XR_SUCCESS) << c->failure;
  }

  /// For tests that misuse the API on purpose: the core validation layer (when enabled) reports
  /// those calls, which is right; such tests then check that it did report.
  void expect_misuse() { misuse_expected_ = true; }

  static std::string write_text(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
  }

  std::unique_ptr<XrClient> c;

 private:
  bool misuse_expected_ = false;
};

/// sRGB encoding of a linear value, as 8-bit.
inline int srgb8(float linear) {
  float s = linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return int(std::lround(s * 255.0f));
}

}  // namespace wifixr::test
