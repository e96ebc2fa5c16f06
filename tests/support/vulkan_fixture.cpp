// @brief VulkanTest: shared validated context and the per-test validation check.
#include "vulkan_fixture.hpp"

#include <cstdlib>

namespace wifixr::test {

render::VulkanContext& VulkanTest::ctx() {
  static std::unique_ptr<render::VulkanContext> context = [] {
    render::ContextOptions options;
    options.validation = true;
    auto created = render::VulkanContext::create_standalone(options);
    if (!created.ok()) {
      std::fprintf(stderr, "cannot create a validated Vulkan context: %s\n",
                   created.error().message().c_str());
      std::abort();
    }
    return std::move(created).value();
  }();
  return *context;
}

void VulkanTest::SetUp() {
  errors_before_ = ctx().validation().errors;
  warnings_before_ = ctx().validation().warnings;
}

void VulkanTest::TearDown() {
  const auto& log = ctx().validation();
  EXPECT_EQ(log.errors, errors_before_) << "Vulkan validation reported errors during this test";
  EXPECT_EQ(log.warnings, warnings_before_) << "Vulkan validation reported warnings during this test";
}

}  // namespace wifixr::test
