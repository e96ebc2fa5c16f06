// @brief The walkthrough's comfort hooks: the user's settings (read at start, saved on change),
// the Comfort tab's screenshot button.
#include <ctime>
#include <glm/trigonometric.hpp>
#include <iostream>

#include "walkthrough.hpp"

namespace wifixr::app {

void Walkthrough::load_user_settings() {
  settings_path_ = user_settings_path();
  LoadedSettings loaded = app::load_user_settings(settings_path_);
  settings_may_save_ = loaded.may_save;
  comfort_tab_ = ComfortTab(loaded.settings.comfort);
  if (!loaded.warning.empty()) {
    std::cerr << "warning: settings: " << loaded.warning << std::endl;
    comfort_tab_.set_message(loaded.warning);
  }
}

void Walkthrough::after_panel_update() {
  if (comfort_tab_.take_changed()) {
    if (!settings_may_save_) {
      comfort_tab_.set_message("settings not saved: " + settings_path_.string() + " could not be set aside");
    } else if (auto saved = save_user_settings(settings_path_, UserSettings{comfort_tab_.settings()});
               !saved.ok()) {
      comfort_tab_.set_message("settings not saved: " + saved.error().message());
      std::cerr << "warning: settings not saved: " << saved.error().message() << std::endl;
    }
  }
  if (comfort_tab_.take_screenshot_request()) screenshot_wanted_ = true;
}

void Walkthrough::write_pending_screenshot() {
  if (!screenshot_.pending()) return;
  screenshot_wanted_ = false;
  live_->frames->wait_all();  // this frame's commands, the copy included, have completed
  const std::filesystem::path folder = scene_.manifest.file.parent_path() / "screenshots";
  const std::string name = screenshot_name(std::time(nullptr), head_enu_, glm::degrees(stage_.yaw_rad));
  const std::filesystem::path path = unused_screenshot_path(folder, name);
  if (auto written = screenshot_.write(path); !written.ok()) {
    comfort_tab_.set_message("screenshot failed: " + written.error().message());
    std::cerr << "warning: screenshot failed: " << written.error().message() << std::endl;
    return;
  }
  comfort_tab_.set_message("screenshot: " + path.filename().string());
  if (options_.print_progress) std::cout << "screenshot " << path.string() << std::endl;
}

}  // namespace wifixr::app
