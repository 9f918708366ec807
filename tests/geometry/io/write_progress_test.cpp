// writePoints reports progress while it writes, and a cancel thrown from the
// progress callback stops the write and leaves no file: a 10^7-point file
// takes seconds to write, and Ctrl-C must not wait for it (nor leave it).
#include <catch2/catch.hpp>

#include <stdexcept>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/write_points.hpp"

using namespace pcflow;
using pcflow::test::TempDir;

namespace {

// 10^5 points of 15 or more digits a coordinate: 2.4 MB of binary PLY and
// more as text, two or more of the writers' 1 MB flushes in every format.
PointTable cloud() {
  PointTable table;
  for (int i = 1; i <= 100000; ++i) table.positions.emplace_back(i / 3.0, i / 7.0, i / 11.0);
  return table;
}

struct StopWrite : std::runtime_error {
  StopWrite() : std::runtime_error("stop") {}
};

}  // namespace

TEST_CASE("writePoints counts every point through its progress callback", "[io]") {
  TempDir dir;
  const PointTable table = cloud();
  for (const PointFormat format : {PointFormat::ply, PointFormat::ply_ascii, PointFormat::xyz}) {
    std::size_t done = 0, calls = 0;
    writePoints(table, dir / "out.ply", format, [&](std::size_t items) {
      done += items;
      ++calls;
    });
    CHECK(done == table.positions.size());
    CHECK(calls > 1);  // during the write, not only at its end
  }
}

TEST_CASE("a cancel thrown from writePoints' progress leaves neither the file nor a temp file", "[io]") {
  TempDir dir;
  const PointTable table = cloud();
  for (const PointFormat format : {PointFormat::ply, PointFormat::ply_ascii, PointFormat::xyz}) {
    std::size_t done = 0;
    CHECK_THROWS_AS(writePoints(table, dir / "out.ply", format,
                                [&](std::size_t items) {
                                  done += items;
                                  throw StopWrite();
                                }),
                    StopWrite);
    CHECK(done < table.positions.size());  // it stopped before the end
    CHECK(dir.entries().empty());
  }
}
