// Items of a vector found by their id through a hash index built once. ImageSet's
// CameraIndex / ImageIndex / PointIndex search linearly: right for one look-up, quadratic
// for one per row of a file or per point of a report (at 200,000 points the report's
// truth section was 41 % of an adjustment's profile, docs/performance.md).
#ifndef BORESIGHT_BA_MODEL_ID_LOOKUP_H_
#define BORESIGHT_BA_MODEL_ID_LOOKUP_H_

#include <string>
#include <unordered_map>
#include <vector>

namespace boresight {

template <typename T>
class IdLookup {
 public:
  // `id` names the item's id member (`id` for cameras, images and points; `point_id` for
  // truth points). A repeated id maps to its first item, as the linear searches do.
  explicit IdLookup(const std::vector<T>& items, std::string T::*id = &T::id) {
    index_.reserve(items.size());
    for (size_t i = 0; i < items.size(); ++i)
      index_.emplace(items[i].*id, static_cast<int>(i));
  }
  // The item's index, or -1.
  int operator()(const std::string& id) const {
    const auto it = index_.find(id);
    return it == index_.end() ? -1 : it->second;
  }

 private:
  std::unordered_map<std::string, int> index_;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_ID_LOOKUP_H_
