/// @brief Frame capture: copies submitted swapchain images to host memory on the application's
/// queue and writes PNG (colour 8-bit RGB, depth 16-bit grey) plus one JSON record per frame.
///
/// Thread rules: submit()/drain() are called by the runtime under its lock on the thread that
/// calls xrEndFrame / xrDestroySession; a worker thread owned by this object waits for each copy's
/// fence and encodes and writes the files, so the application's frame only pays for recording and
/// submitting the copy (unless all slots are still being written, then submit() waits for one).
/// Files are written atomically (temporary name + rename); the JSON is written after the frame's
/// images, so its presence means the frame is complete.
#pragma once

#include <openxr/openxr.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "host_buffer.hpp"
#include "vk_fns.hpp"

namespace wifixr::sim {

/// One image region to capture. The image must be in `layout` and owned by the capture queue.
struct CaptureCopy {
  VkImage image = VK_NULL_HANDLE;  ///< observed; the swapchain owns it and outlives the copy
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  uint32_t array_layer = 0;
  XrRect2Di rect{};
  std::string file;  ///< PNG path
};

class CaptureWriter {
 public:
  /// `vk` and `queue` are observed and must outlive this object. Creates nothing on the GPU yet.
  CaptureWriter(const VkFns& vk, VkQueue queue, uint32_t queue_family, int png_level);
  ~CaptureWriter();
  CaptureWriter(const CaptureWriter&) = delete;
  CaptureWriter& operator=(const CaptureWriter&) = delete;

  /// Records and submits the copies; the worker writes the PNGs, then `json_text` to `json_path`.
  /// Returns false (with `error`) if a Vulkan call failed; nothing is written for that frame.
  bool submit(std::vector<CaptureCopy> copies, std::string json_path, std::string json_text,
              std::string& error);

  /// Blocks until every submitted frame is written (or failed). Safe to call repeatedly.
  void drain();

  /// Number of write failures so far (each is also printed to stderr).
  unsigned failures() const;

  /// True when `format` is one capture can encode.
  static bool supports(VkFormat format);

 private:
  struct Slot {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    std::vector<HostBuffer> buffers;
    std::vector<CaptureCopy> copies;
    std::string json_path, json_text;
    bool busy = false;
  };

  bool ensure_buffer(HostBuffer& b, VkDeviceSize size, std::string& error);
  void worker_main();
  void write_slot(Slot& s);
  /// Converts, encodes and writes image `i` of `s`; throws std::runtime_error on failure.
  void write_image(const Slot& s, size_t i) const;

  const VkFns& vk_;
  VkQueue queue_;
  uint32_t queue_family_;
  int png_level_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::vector<Slot> slots_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<size_t> pending_;
  bool stop_ = false;
  unsigned failures_ = 0;
  std::thread worker_;
};

/// Encodes `rgb` (w × h, 3 bytes a pixel, row 0 at top) as an 8-bit RGB PNG (`srgb`: with the
/// sRGB chunk) and writes it atomically. Returns false on failure.
bool write_rgb_png(const std::string& path, const std::vector<unsigned char>& rgb, uint32_t w, uint32_t h,
                   bool srgb, int level);

/// Writes `bytes` to `path` through a temporary file and rename. Returns false on failure.
bool write_file_atomically(const std::string& path, const void* bytes, size_t size);

}  // namespace wifixr::sim
