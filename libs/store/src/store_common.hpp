#pragma once
// What both databases share: vectors as JSON text (17 significant digits: read back bit for
// bit), the team's identity, and the check that a file belongs to this team and this process.

#include "sqlite.hpp"

#include "trustalloc/core/scenario.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace trustalloc::store {

/// WAL journal (a committed transaction survives a kill at any point) and the meta table.
inline constexpr const char* kCommonSchema = R"sql(
PRAGMA journal_mode = WAL;
PRAGMA synchronous = NORMAL;
CREATE TABLE IF NOT EXISTS meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
)sql";

inline std::string to_json(const Vector& v) {
  std::string s = "[";
  char buffer[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", v[i]);
    if (i) s += ",";
    s += buffer;
  }
  return s + "]";
}

inline Vector from_json(const std::string& text, const std::string& path) {
  std::vector<double> values;
  const char* p = text.c_str();
  if (*p != '[') throw StoreError(path + ": damaged vector '" + text + "'");
  ++p;
  while (*p && *p != ']') {
    char* end = nullptr;
    values.push_back(std::strtod(p, &end));
    if (end == p) throw StoreError(path + ": damaged vector '" + text + "'");
    p = end;
    if (*p == ',') ++p;
  }
  return Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

inline std::string team_ids(const Scenario& s) {
  std::string ids;
  for (const auto& a : s.agents) ids += (ids.empty() ? "" : ",") + a.id;
  return ids;
}

/// Each (key, value) must be the one stored, or is stored when absent; a mismatch throws a
/// StoreError naming the file, the key and both values.
inline void check_meta(sql::Database& db,
                       const std::vector<std::pair<std::string, std::string>>& expected) {
  sql::Statement get(db, "SELECT value FROM meta WHERE key = ?");
  sql::Statement put(db, "INSERT INTO meta (key, value) VALUES (?, ?)");
  for (const auto& [key, value] : expected) {
    get.bind(1, key);
    if (get.step()) {
      const std::string held = get.text(0);
      if (held != value) {
        throw StoreError(db.path() + ": the state database is for " + key + " '" + held +
                         "', not '" + value + "'");
      }
    } else {
      put.bind(1, key).bind(2, value).run();
    }
    get.reset();
  }
}

}  // namespace trustalloc::store
