#include "fishsim/csv_compare.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace fishsim {
namespace {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> SplitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Reads a CSV; returns an error message or "".
std::string Read(const std::string& path, Table& t) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path + ": is a folder, not a CSV file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot read the file";
  std::string line;
  if (!std::getline(in, line) || line.empty()) return path + ":1: no header row";
  if (line.back() == '\r') line.pop_back();  // CRLF files compare like LF ones
  t.header = SplitLine(line);
  for (long n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    t.rows.push_back(SplitLine(line));
    if (t.rows.back().size() != t.header.size())
      return path + ":" + std::to_string(n) + ": " + std::to_string(t.rows.back().size()) +
             " cells, the header has " + std::to_string(t.header.size());
  }
  return "";
}

// The index of column name in header, or header.size().
size_t Find(const std::vector<std::string>& header, const std::string& name) {
  size_t c = 0;
  while (c < header.size() && header[c] != name) ++c;
  return c;
}

bool ParseNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace

CompareResult CompareCsv(const std::string& expected_path, const std::string& actual_path,
                         const CompareTolerance& tol, const std::vector<std::string>& columns,
                         ExtraColumns extra) {
  CompareResult out;
  Table e, a;
  for (auto [path, table] : {std::pair{&expected_path, &e}, std::pair{&actual_path, &a}}) {
    const std::string err = Read(*path, *table);
    if (!err.empty()) {
      out.status = 2;
      out.message = err;
      return out;
    }
  }
  if (extra == ExtraColumns::kError && e.header != a.header) {
    out.status = 2;
    out.message = "the headers differ: " + expected_path + " and " + actual_path +
                  " do not have the same columns in the same order";
    return out;
  }
  if (e.rows.size() != a.rows.size()) {
    out.status = 2;
    out.message = "the row counts differ: " + std::to_string(e.rows.size()) + " in " +
                  expected_path + ", " + std::to_string(a.rows.size()) + " in " + actual_path;
    return out;
  }
  // Columns to compare: (expected index, actual index).
  std::vector<std::pair<size_t, size_t>> idx;
  if (columns.empty() && extra == ExtraColumns::kError) {
    // Equal headers: every column, by position.
    for (size_t c = 0; c < e.header.size(); ++c) idx.emplace_back(c, c);
  } else {
    // By name: the expected file's columns (or those asked for) must be in both files.
    for (const std::string& name : columns.empty() ? e.header : columns) {
      const size_t c = Find(e.header, name), ac = Find(a.header, name);
      if (c == e.header.size() || ac == a.header.size()) {
        out.status = 2;
        out.message =
            "no column '" + name + "' in " + (c == e.header.size() ? expected_path : actual_path);
        return out;
      }
      idx.emplace_back(c, ac);
    }
  }
  out.rows = static_cast<long>(e.rows.size());
  // The first divergence is the earliest row with a mismatch (leftmost column within it).
  size_t first_row = e.rows.size();
  for (const auto& [c, ac] : idx) {
    ColumnError ce;
    ce.column = e.header[c];
    // A text column is text in every row of both files.
    bool text = true;
    for (size_t r = 0; r < e.rows.size() && text; ++r) {
      double v;
      text = !ParseNumber(e.rows[r][c], v) && !ParseNumber(a.rows[r][ac], v);
    }
    for (size_t r = 0; r < e.rows.size(); ++r) {
      double t = 0;
      ParseNumber(e.rows[r][0], t);
      const std::string& es = e.rows[r][c];
      const std::string& as = a.rows[r][ac];
      bool bad = false;
      double err = 0, ev = 0, av = 0;
      if (text) {
        bad = es != as;
      } else {
        if (!ParseNumber(es, ev) || !ParseNumber(as, av)) {
          out.status = 2;
          out.message = (ParseNumber(es, ev) ? actual_path : expected_path) + ":" +
                        std::to_string(r + 2) + ": column '" + ce.column + "' is not a number ('" +
                        (ParseNumber(es, ev) ? as : es) + "')";
          out.columns.clear();
          return out;
        }
        err = std::abs(av - ev);
        bad = !(err <= tol.atol + tol.rtol * std::abs(ev));  // NaN counts as a mismatch
        if (err > ce.max_error || std::isnan(err)) {
          ce.max_error = err;
          ce.at_time = t;
        }
      }
      if (bad) {
        ++ce.mismatches;
        if (r < first_row) {
          first_row = r;
          std::ostringstream os;
          os.precision(17);
          os << "first divergence at t = " << t << " (row " << r + 2 << "), column '" << ce.column
             << "': expected " << es << ", actual " << as;
          if (!text) os << ", error " << err << " > " << tol.atol + tol.rtol * std::abs(ev);
          out.message = os.str();
        }
      }
    }
    out.columns.push_back(ce);
  }
  out.status = first_row < e.rows.size() ? 1 : 0;
  return out;
}

}  // namespace fishsim
