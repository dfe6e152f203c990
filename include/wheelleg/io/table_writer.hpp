#pragma once
/// @file table_writer.hpp
/// Streaming writers for firmware parameter tables: CSV (RFC 4180), JSON, C99 header and
/// ROS 2 parameter YAML. Shared by every table command (rod-table, rim-angle --table, ...).
///
/// Rows are streamed: memory stays flat however many rows a table has. Metadata (grid axes,
/// provenance, interpolation error, ...) is given up front, so every format can state it.
/// CSV has no place for metadata inside RFC 4180 data; the CSV writer puts it in a sidecar
/// `<file>.meta.json` when writing to a file (see write_table_sidecar()).
#include <cstddef>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace wheelleg::io {

enum class TableFormat { Csv, Json, CHeader, Ros2Yaml };

/// Parses "csv", "json", "c-header", "ros2-yaml"; anything else throws InputError naming `flag`.
TableFormat parse_table_format(const std::string& flag, const std::string& text);

/// One column of a table.
struct TableColumn {
  enum class Type { Real, Integer, Label };
  std::string name;               ///< with unit, e.g. "extension_mm"
  Type type = Type::Real;
  int decimals = 6;               ///< Real: digits after the decimal point
  std::vector<std::string> labels;  ///< Label: the allowed values (C header: enum of indices)
};

/// A regular grid axis of the table. Rows run row-major: the last axis varies fastest.
struct TableAxis {
  std::string name;               ///< column name of the axis, e.g. "tread_mm"
  double origin = 0;
  double step = 0;
  std::size_t count = 0;
};

/// Everything a table states besides its rows.
struct TableMeta {
  std::string name;               ///< C identifier stem, e.g. "wheelleg_rod_table"
  std::string title;              ///< one line for people
  std::string tool_version;
  std::string robot_name;
  std::string robot_sha256;
  std::string command_line;
  std::vector<TableAxis> axes;
  std::size_t row_count = 0;      ///< rows that will be written (product of axis counts for a grid)
  /// Extra named facts, e.g. {"max_bilinear_error_mm", 3.2e-4}; written into every format.
  std::vector<std::pair<std::string, nlohmann::json>> facts;
  std::string usage;              ///< how firmware indexes and interpolates the table
};

/// Formats `v` with `decimals` digits after the point into `buf` (>= 64 bytes); returns the
/// length. Shared by every writer; "-0.000" is written as "0.000".
std::size_t format_fixed(char* buf, double v, int decimals);

/// One cell of a row: a number (Real/Integer) or a label index (Label).
struct TableCell {
  double number = 0;
  std::size_t label = 0;
};

class TableWriter {
 public:
  virtual ~TableWriter() = default;
  /// Writes one row; `cells` has one entry per column.
  virtual void row(const std::vector<TableCell>& cells) = 0;
  /// Closes the table (footers, buffered columns). Call exactly once after the last row.
  virtual void finish() = 0;
};

/// A writer for `format` onto `out`. The header (if any) is written immediately.
std::unique_ptr<TableWriter> make_table_writer(TableFormat format, std::ostream& out,
                                               const TableMeta& meta,
                                               std::vector<TableColumn> columns);

/// The metadata as JSON (the CSV sidecar's content, and the JSON format's "meta").
nlohmann::json table_meta_json(const TableMeta& meta, const std::vector<TableColumn>& columns);

/// The one way every table command writes its output. With a `path`, the table is written
/// atomically and, for CSV, its metadata to `<path>.meta.json`; both files are complete before
/// either is renamed into place, the table first, so a failure never leaves a sidecar without
/// its table. With an empty `path` the table goes to `out`; CSV then has nowhere to state its
/// facts, so they go to `diag` as one line "<meta.name>: <fact> = <value>, ...". The same holds
/// for a `path` that is no regular file (a FIFO, /dev/null, /dev/stdout: io::check_output_file):
/// it is written directly and gets no sidecar.
/// `rows` streams the rows into the writer it is given; finish() is called here.
/// The checks write_table_output's targets get, for a command to run before its computation:
/// io::check_output_file on `path` and, for CSV into a regular file, on its sidecar.
void check_table_output(const std::string& path, TableFormat format);

void write_table_output(const std::string& path, TableFormat format, const TableMeta& meta,
                        const std::vector<TableColumn>& columns,
                        const std::function<void(TableWriter&)>& rows, std::ostream& out,
                        std::ostream& diag);

}  // namespace wheelleg::io
