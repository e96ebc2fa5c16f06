// @brief VulkanContext: standalone creation on lavapipe and adoption of foreign handles.
#include <gtest/gtest.h>

#include "render/frame_ring.hpp"
#include "render/gpu_resources.hpp"
#include "render/vk_check.hpp"
#include "render/vk_context.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;
using wifixr::test::VulkanTest;

TEST_F(VulkanTest, StandaloneContextHasGraphicsQueueAndValidation) {
  auto& c = ctx();
  EXPECT_NE(c.device(), VK_NULL_HANDLE);
  EXPECT_NE(c.queue(), VK_NULL_HANDLE);
  EXPECT_TRUE(c.owns_device());
  EXPECT_GE(c.properties().apiVersion, VK_API_VERSION_1_3);
}

TEST_F(VulkanTest, AdoptedContextUsesButNeverDestroysForeignDevice) {
  auto& owner = ctx();
  {
    render::AdoptedDevice handles{
        owner.instance(),  owner.physical_device(), owner.device(), owner.queue_family(), 0,
        VK_API_VERSION_1_3};
    auto adopted = render::VulkanContext::adopt(handles, {});
    ASSERT_TRUE(adopted.ok()) << adopted.error().message();
    EXPECT_FALSE((*adopted)->owns_device());
    EXPECT_EQ((*adopted)->queue(), owner.queue());
    // Work through the adopted context: a buffer round trip.
    std::vector<std::uint32_t> data = {1, 2, 3, 4};
    auto buf = render::make_device_buffer(**adopted, std::as_bytes(std::span(data)),
                                          VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    EXPECT_EQ(buf.size(), 16u);
  }
  // The owner's device must still work after the adopted context is gone.
  std::vector<std::uint32_t> data = {5, 6};
  auto buf =
      render::make_device_buffer(owner, std::as_bytes(std::span(data)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  EXPECT_EQ(buf.size(), 8u);
}

TEST_F(VulkanTest, AdoptRejectsMissingHandles) {
  auto adopted = render::VulkanContext::adopt({}, {});
  ASSERT_FALSE(adopted.ok());
  EXPECT_NE(adopted.error().message().find("must all be given"), std::string::npos);
}

TEST_F(VulkanTest, DeferredDeletionRunsOnlyAfterTheFrameCompletes) {
  render::FrameRing ring(ctx(), 2);
  int deleted = 0;
  ring.begin();
  ring.defer([&] { ++deleted; });
  ring.submit();
  EXPECT_EQ(deleted, 0);  // still owned by frame 1
  ring.begin();           // slot 2: frame 1 may still be running
  ring.submit();
  EXPECT_EQ(deleted, 0);
  ring.begin();  // slot 1 again: its fence waited, deletions run
  EXPECT_EQ(deleted, 1);
  ring.submit();
}

TEST(VulkanCheck, ErrorNamesTheCallAndLocation) {
  try {
    VK_CHECK(VK_ERROR_DEVICE_LOST);
    FAIL() << "VK_CHECK did not throw";
  } catch (const render::VulkanError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << what;
    EXPECT_NE(what.find("test_vk_context.cpp"), std::string::npos) << what;
    EXPECT_EQ(e.result(), VK_ERROR_DEVICE_LOST);
  }
}
