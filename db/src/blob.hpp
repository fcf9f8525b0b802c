#pragma once
// Vectors of doubles as SQLite blobs: the host's 8-byte doubles, back to back (docs/db_schema.md). An empty
// vector is a zero-length blob, never NULL.
#include <cstring>
#include <vector>

namespace seaway::db::detail {

inline std::vector<unsigned char> to_blob(const std::vector<double>& values) {
  std::vector<unsigned char> blob(values.size() * sizeof(double));
  if (!values.empty()) std::memcpy(blob.data(), values.data(), blob.size());
  return blob;
}

inline std::vector<double> from_blob(const std::vector<unsigned char>& blob) {
  std::vector<double> values(blob.size() / sizeof(double));
  if (!values.empty()) std::memcpy(values.data(), blob.data(), values.size() * sizeof(double));
  return values;
}

}  // namespace seaway::db::detail
