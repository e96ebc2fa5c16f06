// @brief Capture copies (Vulkan) and PNG/JSON writing on a worker thread.
#include "capture.hpp"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "common/atomic_file.hpp"

namespace wifixr::sim {
namespace {

constexpr size_t kSlots = 3;

bool is_depth(VkFormat f) {
  return f == VK_FORMAT_D16_UNORM || f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D24_UNORM_S8_UINT ||
         f == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

uint32_t texel_bytes(VkFormat f) {
  return f == VK_FORMAT_D16_UNORM ? 2u : 4u;
}

void png_write_to_vector(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void png_flush_noop(png_structp) {}

// Kept free of C++ objects with destructors: libpng reports errors by longjmp.
bool encode_png(std::vector<unsigned char>* out, png_bytep* rows, uint32_t w, uint32_t h, bool grey16,
                bool srgb, int level) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, png_write_to_vector, png_flush_noop);
  png_set_compression_level(png, level);
  // libpng's default adaptive filtering tries every filter per row and dominates the time; the
  // cheap SUB filter keeps most of the gain for flat renders (none at all when not compressing).
  png_set_filter(png, PNG_FILTER_TYPE_BASE, level == 0 ? PNG_FILTER_NONE : PNG_FILTER_SUB);
  png_set_IHDR(png, info, w, h, grey16 ? 16 : 8, grey16 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  if (grey16) png_set_swap(png);  // our 16-bit samples are little-endian; PNG stores big-endian
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool write_rgb_png(const std::string& path, const std::vector<unsigned char>& rgb, uint32_t w, uint32_t h,
                   bool srgb, int level) {
  std::vector<png_bytep> rows(h);
  for (uint32_t y = 0; y < h; ++y) rows[y] = const_cast<unsigned char*>(rgb.data()) + size_t(y) * w * 3;
  std::vector<unsigned char> encoded;
  if (!encode_png(&encoded, rows.data(), w, h, false, srgb, level)) return false;
  return write_file_atomically(path, encoded.data(), encoded.size());
}

bool write_file_atomically(const std::string& path, const void* bytes, size_t size) {
  // common's writer: refuses a folder, FIFO or device at the target, follows symlinks on purpose.
  return wifixr::write_file_atomic(path, std::span(static_cast<const std::byte*>(bytes), size)).ok();
}

bool CaptureWriter::supports(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
      return true;
    default:
      return is_depth(f);
  }
}

CaptureWriter::CaptureWriter(const VkFns& vk, VkQueue queue, uint32_t queue_family, int png_level)
    : vk_(vk), queue_(queue), queue_family_(queue_family), png_level_(png_level) {
  worker_ = std::thread([this] { worker_main(); });
}

CaptureWriter::~CaptureWriter() {
  drain();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
  for (auto& s : slots_) {
    for (auto& b : s.buffers) destroy_host_buffer(vk_, b);
    if (s.fence) vk_.vkDestroyFence(vk_.device, s.fence, nullptr);
  }
  if (pool_) vk_.vkDestroyCommandPool(vk_.device, pool_, nullptr);  // frees the command buffers
}

unsigned CaptureWriter::failures() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failures_;
}

bool CaptureWriter::ensure_buffer(HostBuffer& b, VkDeviceSize size, std::string& error) {
  if (b.buffer && b.size >= size) return true;
  return create_host_buffer(vk_, size, "a capture buffer", b, error);
}

bool CaptureWriter::submit(std::vector<CaptureCopy> copies, std::string json_path, std::string json_text,
                           std::string& error) {
  if (!pool_) {
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = queue_family_;
    if (vk_.vkCreateCommandPool(vk_.device, &pi, nullptr, &pool_) != VK_SUCCESS) {
      error = "vkCreateCommandPool failed for capture";
      return false;
    }
    slots_.resize(kSlots);
    for (auto& s : slots_) {
      VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      ai.commandPool = pool_;
      ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      ai.commandBufferCount = 1;
      VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      if (vk_.vkAllocateCommandBuffers(vk_.device, &ai, &s.cmd) != VK_SUCCESS ||
          vk_.vkCreateFence(vk_.device, &fi, nullptr, &s.fence) != VK_SUCCESS) {
        error = "cannot create capture command buffers";
        return false;
      }
    }
  }
  // A free slot; if the writer is behind, wait for it (the only stall capture can add).
  size_t index = 0;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    auto free_slot = [&] {
      for (size_t i = 0; i < slots_.size(); ++i)
        if (!slots_[i].busy) {
          index = i;
          return true;
        }
      return false;
    };
    cv_.wait(lock, free_slot);
    slots_[index].busy = true;
  }
  Slot& s = slots_[index];
  auto give_up = [&](const char* why) {
    error = why;
    std::lock_guard<std::mutex> lock(mutex_);
    s.busy = false;
    cv_.notify_all();
    return false;
  };
  if (s.buffers.size() < copies.size()) s.buffers.resize(copies.size());
  for (size_t i = 0; i < copies.size(); ++i) {
    VkDeviceSize bytes = VkDeviceSize(copies[i].rect.extent.width) *
                         VkDeviceSize(copies[i].rect.extent.height) * texel_bytes(copies[i].format);
    if (!ensure_buffer(s.buffers[i], bytes, error)) return give_up(error.c_str());
  }
  if (vk_.vkResetFences(vk_.device, 1, &s.fence) != VK_SUCCESS ||
      vk_.vkResetCommandBuffer(s.cmd, 0) != VK_SUCCESS)
    return give_up("cannot reset a capture command buffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (vk_.vkBeginCommandBuffer(s.cmd, &begin) != VK_SUCCESS) return give_up("vkBeginCommandBuffer failed");
  for (size_t i = 0; i < copies.size(); ++i) {
    const CaptureCopy& c = copies[i];
    const bool depth = is_depth(c.format);
    VkImageAspectFlags aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    // Barriers name the full aspect set of combined depth/stencil formats, as layouts require.
    VkImageAspectFlags barrier_aspect = aspect;
    if (c.format == VK_FORMAT_D24_UNORM_S8_UINT || c.format == VK_FORMAT_D32_SFLOAT_S8_UINT)
      barrier_aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
    VkPipelineStageFlags writer_stages =
        depth ? (VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT)
              : VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkAccessFlags writer_access =
        depth ? VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT : VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkImageMemoryBarrier to_src{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    // The application may also have written with transfers or compute before releasing.
    to_src.srcAccessMask = writer_access | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    to_src.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    to_src.oldLayout = c.layout;
    to_src.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    to_src.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_src.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_src.image = c.image;
    to_src.subresourceRange = {barrier_aspect, 0, 1, c.array_layer, 1};
    vk_.vkCmdPipelineBarrier(s.cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                             nullptr, 0, nullptr, 1, &to_src);
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, 0, c.array_layer, 1};
    region.imageOffset = {c.rect.offset.x, c.rect.offset.y, 0};
    region.imageExtent = {uint32_t(c.rect.extent.width), uint32_t(c.rect.extent.height), 1};
    vk_.vkCmdCopyImageToBuffer(s.cmd, c.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.buffers[i].buffer, 1,
                               &region);
    VkImageMemoryBarrier back = to_src;
    back.srcAccessMask = 0;  // a read needs no availability, only ordering before later writes
    back.dstAccessMask = writer_access | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    back.newLayout = c.layout;
    vk_.vkCmdPipelineBarrier(s.cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_PIPELINE_STAGE_ALL_COMMANDS_BIT | writer_stages, 0, 0, nullptr, 0, nullptr, 1,
                             &back);
  }
  VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vk_.vkCmdPipelineBarrier(s.cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0,
                           nullptr, 0, nullptr);
  if (vk_.vkEndCommandBuffer(s.cmd) != VK_SUCCESS) return give_up("vkEndCommandBuffer failed");
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &s.cmd;
  if (vk_.vkQueueSubmit(queue_, 1, &si, s.fence) != VK_SUCCESS)
    return give_up("vkQueueSubmit failed for capture");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s.copies = std::move(copies);
    s.json_path = std::move(json_path);
    s.json_text = std::move(json_text);
    pending_.push_back(index);
  }
  cv_.notify_all();
  return true;
}

void CaptureWriter::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] {
    return pending_.empty() &&
           std::none_of(slots_.begin(), slots_.end(), [](const Slot& s) { return s.busy; });
  });
}

void CaptureWriter::worker_main() {
  for (;;) {
    size_t index = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || !pending_.empty(); });
      if (pending_.empty()) return;
      index = pending_.front();
      pending_.pop_front();
    }
    try {
      write_slot(slots_[index]);
    } catch (const std::exception& e) {  // never let a write failure end the process
      std::fprintf(stderr, "wifixr_simulator: capture: %s\n", e.what());
      std::lock_guard<std::mutex> lock(mutex_);
      ++failures_;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      slots_[index].busy = false;
    }
    cv_.notify_all();
  }
}

void CaptureWriter::write_slot(Slot& s) {
  auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "wifixr_simulator: capture: %s\n", what.c_str());
    std::lock_guard<std::mutex> lock(mutex_);
    ++failures_;
  };
  if (vk_.vkWaitForFences(vk_.device, 1, &s.fence, VK_TRUE, UINT64_MAX) != VK_SUCCESS) {
    fail("waiting for the copy failed");
    return;
  }
  // Each image is converted, encoded and written on its own thread (two eyes: two cores).
  std::vector<char> ok_each(s.copies.size(), 0);
  auto write_one = [&](size_t i) noexcept {
    try {
      write_image(s, i);
      ok_each[i] = 1;
    } catch (const std::exception& e) {  // no exception may end the process
      fail(e.what());
    }
  };
  std::vector<std::thread> helpers;
  try {
    for (size_t i = 1; i < s.copies.size(); ++i) helpers.emplace_back(write_one, i);
  } catch (const std::system_error&) {
    // No thread to spare: the remaining images are written on this one below.
  }
  for (size_t i = helpers.size() + 1; i < s.copies.size(); ++i) write_one(i);
  if (!s.copies.empty()) write_one(0);
  for (auto& t : helpers) t.join();
  const bool ok = std::all_of(ok_each.begin(), ok_each.end(), [](char v) { return v != 0; });
  if (ok && !write_file_atomically(s.json_path, s.json_text.data(), s.json_text.size()))
    fail("cannot write " + s.json_path);
}

void CaptureWriter::write_image(const Slot& s, size_t i) const {
  const CaptureCopy& c = s.copies[i];
  const HostBuffer& b = s.buffers[i];
  invalidate_host_buffer(vk_, b);
  const uint32_t w = uint32_t(c.rect.extent.width), h = uint32_t(c.rect.extent.height);
  const bool depth = is_depth(c.format);
  const auto* src = static_cast<const unsigned char*>(b.mapped);
  const size_t n = size_t(w) * h;
  std::vector<unsigned char> pixels;
  if (!depth) {
    pixels = rgb_from_texels(src, n, c.format);
  } else {
    pixels.resize(n * 2);
    auto* out16 = reinterpret_cast<uint16_t*>(pixels.data());
    for (size_t p = 0; p < n; ++p) {
      double d = 0.0;
      if (c.format == VK_FORMAT_D16_UNORM) {
        uint16_t v;
        std::memcpy(&v, src + p * 2, 2);
        out16[p] = v;
        continue;
      }
      if (c.format == VK_FORMAT_D24_UNORM_S8_UINT) {
        uint32_t v;
        std::memcpy(&v, src + p * 4, 4);
        d = double(v & 0xFFFFFFu) / 16777215.0;
      } else {
        float v;
        std::memcpy(&v, src + p * 4, 4);
        d = std::isfinite(v) ? v : 0.0;
      }
      out16[p] = uint16_t(std::lround(std::clamp(d, 0.0, 1.0) * 65535.0));
    }
  }
  std::vector<png_bytep> rows(h);
  const size_t stride = size_t(w) * (depth ? 2 : 3);
  for (uint32_t y = 0; y < h; ++y) rows[y] = pixels.data() + y * stride;
  const bool srgb = c.format == VK_FORMAT_R8G8B8A8_SRGB || c.format == VK_FORMAT_B8G8R8A8_SRGB;
  std::vector<unsigned char> encoded;
  if (!encode_png(&encoded, rows.data(), w, h, depth, srgb, png_level_))
    throw std::runtime_error("PNG encoding failed for " + c.file);
  if (!write_file_atomically(c.file, encoded.data(), encoded.size()))
    throw std::runtime_error("cannot write " + c.file);
}

}  // namespace wifixr::sim
