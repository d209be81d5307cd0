// Name look-ups on the Model.
#include "passid/dynamics/model.hpp"

namespace passid::dynamics {

std::optional<int> Model::frameId(std::string_view frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == frame_name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Model::jointId(std::string_view joint_name) const {
  for (std::size_t i = 0; i < joint_names.size(); ++i)
    if (joint_names[i] == joint_name) return static_cast<int>(i);
  return std::nullopt;
}

int Model::requireFrame(std::string_view frame_name) const {
  if (auto id = frameId(frame_name)) return *id;
  throw ModelError("model '" + name + "' has no frame named '" + std::string(frame_name) + "'");
}

}  // namespace passid::dynamics
