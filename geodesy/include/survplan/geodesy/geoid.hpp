#pragma once
// Mean sea level: the EGM96 geoid's height N above the WGS84 ellipsoid, so that a height above mean sea level is
// H = h - N (docs/field.md, "Frames and datums"). Read from the 15-minute grid that PROJ ships (Debian's
// proj-data: /usr/share/proj/egm96_15.gtx, NOAA's GTX layout) and interpolated bilinearly, as PROJ's cs2cs does.
#include <string>
#include <vector>

namespace survplan {

class Geoid {
public:
  /// The grid at $SURVPLAN_GEOID, else at default_path(); nullptr when neither is readable (then mean sea level is
  /// refused with geoid_missing_message()).
  static const Geoid* installed();
  static std::string default_path();
  static std::string missing_message(const std::string& what);

  /// N at a point [m]; latitude -90..90, longitude -180..180.
  double undulation(double latitude, double longitude) const;

  /// Reads a GTX grid; throws InputError naming the file when it is not one.
  explicit Geoid(const std::string& path);

private:
  double south_ = 0.0, west_ = 0.0, dlat_ = 0.0, dlon_ = 0.0;
  int rows_ = 0, columns_ = 0;
  std::vector<float> values_;  // row-major from the south-west corner
  double at(int row, int column) const;
};

/// Height above mean sea level of a point of ellipsoidal height h; throws InputError (naming `what`) when no geoid
/// is installed.
double amsl_height(double latitude, double longitude, double h, const std::string& what);
/// The inverse: the ellipsoidal height of a point H above mean sea level.
double ellipsoidal_height_of_amsl(double latitude, double longitude, double amsl, const std::string& what);

}  // namespace survplan
