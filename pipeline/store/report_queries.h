#pragma once
// Read calls of the report (reports/): whole tables for the CSV exports, and the
// column-oriented per-run histories the figures plot. The typed calls of the
// stages (runs.h, stage_runs.h, …) serve everything else.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

// One SQLite value as stored: NULL, INTEGER, REAL or TEXT (BLOBs are exported as
// text; the schema has none).
using Cell = std::variant<std::monostate, std::int64_t, double, std::string>;

// A whole table, rows ordered by primary key (by rowid when it has none).
struct TableDump {
  std::string table;
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
};

// The store's user tables, sorted by name (SQLite's own are left out).
std::vector<std::string> list_tables(const Database& db);
bool has_table(const Database& db, const std::string& table);

// Every row of `table`; a name that is not a table of this store is a StoreError.
TableDump dump_table(const Database& db, const std::string& table);

// Inserts every row of `dump` into its table, columns by name (the inverse of
// dump_table, for restoring an export or building a test store).
void insert_rows(const Database& db, const TableDump& dump);

// How much of a run the video stages have measured.
struct RunDataCounts {
  std::int64_t detections = 0;  // rows of detection (any status)
  std::int64_t angles = 0;      // rows of kinematics with a θ
};
RunDataCounts count_run_data(const Database& db, const std::string& run_id);

// Tracked ball centre of one run, a row per frame in frame order. NaN where the
// tracker found no credible ball.
struct PixelTrack {
  std::vector<std::int64_t> frame;
  std::vector<double> t_s, cx_px, cy_px, radius_px;
  std::vector<std::string> status;  // ok | lost | occluded | rejected
  std::size_t size() const { return t_s.size(); }
};
PixelTrack read_pixel_track(const Database& db, const std::string& run_id);

// θ and its rates of one run (table kinematics), a row per frame. NaN for NULL.
struct AngleTrack {
  std::vector<std::int64_t> frame;
  std::vector<double> t_s, theta_rad, theta_dot_rad_s, theta_ddot_rad_s2;
  std::size_t size() const { return t_s.size(); }
};
AngleTrack read_angle_track(const Database& db, const std::string& run_id);

// Where the ball rests and where the pivot is, in pixels (table reference).
struct ImageReference {
  double rest_x_px = 0, rest_y_px = 0;
  double pivot_x_px = 0, pivot_y_px = 0;
  std::string pivot_source;
};
std::optional<ImageReference> read_image_reference(const Database& db, const std::string& run_id);

// How θ̇ and θ̈ were filtered (table kinematics_filter), for figure captions.
struct FilterDescription {
  std::string method;
  std::optional<double> cutoff_hz;
  std::optional<std::int64_t> order_n;
};
std::optional<FilterDescription> read_filter_description(const Database& db,
                                                         const std::string& run_id);

}  // namespace windbob::store
