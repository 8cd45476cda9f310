#include "survplan/geodesy/geoid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>

#include <fmt/format.h>

#include "survplan/system/error.hpp"

namespace survplan {
namespace {

// GTX is big-endian: a header of four doubles (south, west, latitude step, longitude step) and two int32 (rows,
// columns), then rows x columns float32 from the south-west corner, row by row.
template <class T>
T big_endian(const char* p) {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  U u = 0;
  for (std::size_t k = 0; k < sizeof(T); ++k) u = (u << 8) | static_cast<unsigned char>(p[k]);
  return std::bit_cast<T>(u);
}

}  // namespace

std::string Geoid::default_path() { return "/usr/share/proj/egm96_15.gtx"; }

std::string Geoid::missing_message(const std::string& what) {
  return fmt::format("{} needs mean sea level, and no geoid grid is installed: install Debian's proj-data (it ships "
                     "{}) or set SURVPLAN_GEOID to an EGM96 GTX grid",
                     what, default_path());
}

Geoid::Geoid(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the geoid grid", path));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 40) throw InputError(fmt::format("{}: not a GTX geoid grid (too short)", path));
  south_ = big_endian<double>(bytes.data()), west_ = big_endian<double>(bytes.data() + 8);
  dlat_ = big_endian<double>(bytes.data() + 16), dlon_ = big_endian<double>(bytes.data() + 24);
  rows_ = big_endian<std::int32_t>(bytes.data() + 32), columns_ = big_endian<std::int32_t>(bytes.data() + 36);
  if (!(dlat_ > 0.0) || !(dlon_ > 0.0) || rows_ < 2 || columns_ < 2 || rows_ > 100000 || columns_ > 100000 ||
      bytes.size() != 40 + 4 * static_cast<std::size_t>(rows_) * static_cast<std::size_t>(columns_))
    throw InputError(fmt::format("{}: not a GTX geoid grid (its header and size disagree)", path));
  values_.resize(static_cast<std::size_t>(rows_) * static_cast<std::size_t>(columns_));
  for (std::size_t k = 0; k < values_.size(); ++k) values_[k] = big_endian<float>(bytes.data() + 40 + 4 * k);
}

const Geoid* Geoid::installed() {
  static std::once_flag once;
  static std::unique_ptr<Geoid> geoid;
  std::call_once(once, [] {
    const char* env = std::getenv("SURVPLAN_GEOID");
    const std::string path = env && *env ? env : default_path();
    std::ifstream probe(path, std::ios::binary);
    if (probe) geoid = std::make_unique<Geoid>(path);
  });
  return geoid.get();
}

double Geoid::at(int row, int column) const {
  column = ((column % columns_) + columns_) % columns_;  // the grid wraps round the globe in longitude
  return values_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column)];
}

double Geoid::undulation(double latitude, double longitude) const {
  const double r = std::clamp((latitude - south_) / dlat_, 0.0, static_cast<double>(rows_ - 1));
  double c = (longitude - west_) / dlon_;
  const int r0 = std::min(static_cast<int>(std::floor(r)), rows_ - 2);
  const int c0 = static_cast<int>(std::floor(c));
  const double fr = r - r0, fc = c - c0;
  return (1 - fr) * ((1 - fc) * at(r0, c0) + fc * at(r0, c0 + 1)) + fr * ((1 - fc) * at(r0 + 1, c0) + fc * at(r0 + 1, c0 + 1));
}

double amsl_height(double latitude, double longitude, double h, const std::string& what) {
  const Geoid* g = Geoid::installed();
  if (!g) throw InputError(Geoid::missing_message(what));
  return h - g->undulation(latitude, longitude);
}

double ellipsoidal_height_of_amsl(double latitude, double longitude, double amsl, const std::string& what) {
  const Geoid* g = Geoid::installed();
  if (!g) throw InputError(Geoid::missing_message(what));
  return amsl + g->undulation(latitude, longitude);
}

}  // namespace survplan
