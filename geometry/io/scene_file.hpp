// Files as `pcflow render` and `pcflow view` open them: any point or mesh
// file readPoints reads, plus two kinds of file that only make sense with
// others next to them.
//
//   STEM.normals   a column file (rows nx ny nz, one per point): the points of
//                  its sibling point file STEM.* with these normals
//   MODEL.conf     a Scanalyze alignment (scan_conf.hpp): every scan it lists
//                  that exists, moved into the model's frame
//
// A point file with a sibling STEM.normals of one row per point, and no
// normals of its own, gets them as its `normal` column. Points with a
// non-finite coordinate are dropped, with a warning: what is shown is what
// can be.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"

namespace pcflow {

struct SceneCloud {
  std::string name;  // the file name (a scan's, for a .conf)
  std::filesystem::path source;  // the point file read
  PointTable table;  // faces kept, as readPoints keeps them
  std::vector<std::string> notes = {};  // what was attached from elsewhere
  bool moved = false;                   // positions (and normals) moved by a .conf pose
};

// One cloud, or one per scan found for a .conf; what was skipped is said in
// the tables' warnings, what was attached in the notes. FormatError as readPoints, for a
// .normals file without a sibling point file, and for a .conf none of
// whose scans exists.
std::vector<SceneCloud> readSceneFile(const std::filesystem::path& file);

}  // namespace pcflow
