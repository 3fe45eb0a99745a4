// Whether this amrtwin draws pictures (snapshots, charts, report.html): CMake's AMRTWIN_PICTURES.
// Without them a run folder holds its data only and the picture flags are refused.
#pragma once

namespace amr {

constexpr bool kPicturesBuilt = AMRTWIN_PICTURES;
constexpr const char* kPicturesNotBuilt =
    "pictures are not built in this amrtwin (configured with -DAMRTWIN_PICTURES=OFF: no OSMesa, "
    "PLplot or Assimp)";

}  // namespace amr
