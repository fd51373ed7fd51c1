#include "map/reference_path.h"

#include <algorithm>

#include "core/error.h"

namespace xpmarl {

const PathLaneSpan& ReferencePath::spanAt(double s) const {
  if (spans.empty()) throw Error("reference path '" + name + "' has no lanes");
  auto it = std::upper_bound(spans.begin(), spans.end(), s,
                             [](double v, const PathLaneSpan& span) { return v < span.s_end; });
  return it == spans.end() ? spans.back() : *it;
}

}  // namespace xpmarl
