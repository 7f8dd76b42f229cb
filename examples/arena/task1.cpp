#include "task1.hpp"

#include <cmath>
#include <vector>

namespace arena {

VialField::VialField(const WorldParams& w) : w_(&w) {
  const double d = w.vial_inset;
  vials_ = {{d, d}, {w.width - d, d}, {w.width - d, w.height - d}, {d, w.height - d}};
}

int VialField::update(double now, const Body& picker) {
  int picked = 0;
  for (Vial& v : vials_) {
    if (!v.present && now >= v.respawn_at) v.present = true;
    if (v.present && distance(picker, v.x, v.y) <= w_->pickup_radius) {
      v.present = false;
      v.respawn_at = now + w_->vial_respawn;
      ++picked;
    }
  }
  return picked;
}

void VialField::present(std::vector<double>& xy, std::vector<int>& index) const {
  xy.clear();
  index.clear();
  for (std::size_t i = 0; i < vials_.size(); ++i) {
    if (!vials_[i].present) continue;
    xy.push_back(vials_[i].x);
    xy.push_back(vials_[i].y);
    index.push_back(static_cast<int>(i));
  }
}

}  // namespace arena
