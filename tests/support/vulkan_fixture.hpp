/// @brief A test fixture sharing one validated lavapipe VulkanContext per test binary.
///
/// VK_LAYER_KHRONOS_validation is on; every test fails if the layer reported an error or
/// warning while it ran (the messages are printed).
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "render/vk_context.hpp"

namespace wifixr::test {

class VulkanTest : public ::testing::Test {
 public:
  static render::VulkanContext& ctx();

 protected:
  void SetUp() override;
  void TearDown() override;

 private:
  std::uint32_t errors_before_ = 0;
  std::uint32_t warnings_before_ = 0;
};

}  // namespace wifixr::test
