// The time laws of a maneuver file read from its YAML (docs/maneuvers.md):
// a law is a sequence of terms, each a mapping with one key, its type
// (polynomial, ramp, sinusoid, cosine_bump, quintic, expression, table; and
// for the position law line, helix and circle), whose parameters make one
// term of maneuvers/files/motion_terms.h. Every problem goes to the
// YamlReader with its line and key path; a law with a problem is not made.
#ifndef IFD_MANEUVERS_FILES_LAW_READER_H_
#define IFD_MANEUVERS_FILES_LAW_READER_H_

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/files/motion_terms.h"
#include "yaml-cpp/yaml.h"

namespace ifd {

// A maneuver file's motion and its constraint laws are periodic to this
// relative tolerance (the expressions' derivatives are differences, good to
// about 1e-8).
constexpr double kPeriodicTolerance = 1e-6;

// Reads the laws of a maneuver document for one period T and reference
// speed V (the terms' T and V).
class LawReader {
 public:
  // `amplitude` scales the position law's terms other than line, helix and
  // circle (the path's departures from steady flight), which also go to
  // departures(). Tables are read relative to `directory`.
  LawReader(YamlReader* reader, double period, double speed,
            std::string directory, double amplitude = 1.0)
      : r_(*reader),
        T_(period),
        V_(speed),
        directory_(std::move(directory)),
        amplitude_(amplitude) {}

  YamlReader* reader() { return &r_; }
  // The position law's departures from steady flight, unscaled.
  const VectorLaw& departures() const { return departures_; }

  // A sequence of `size` plain numbers (size < 0: at least one).
  bool ReadNumbers(const YAML::Node& node, const YAML::Mark& mark,
                   const std::string& path, int size,
                   std::vector<double>* values);
  // The sequence of 3 numbers at `key` of `entries` (the mapping at `path`).
  bool ReadVector3(const YamlEntries& entries, const YAML::Mark& mark,
                   const std::string& path, const std::string& key,
                   Eigen::Vector3d* v);
  // The number at `key`; `fallback` where the key is absent (NaN: the key
  // is required). Sets *ok to false on a problem.
  double Number(const YamlEntries& entries, const YAML::Mark& mark,
                const std::string& path, const std::string& key,
                double fallback, bool* ok);

  // A law, a sequence of terms, added to *scalar_law or (`vector`: a
  // vector law, whose scalar terms name an axis) *vector_law; `geometric`:
  // the position law (line, helix and circle allowed). False on a problem.
  bool ReadLaw(const YAML::Node& node, const YAML::Mark& mark,
               const std::string& path, bool vector, bool geometric,
               ScalarLaw* scalar_law, VectorLaw* vector_law);
  // A scalar law given as a plain number (a constant) or a list of terms.
  bool ReadNumberOrLaw(const YamlEntry& entry, const std::string& path,
                       ScalarLaw* law);

 private:
  void ReadTerm(const YAML::Node& item, const std::string& path, bool vector,
                bool geometric, ScalarLaw* scalar_law, VectorLaw* vector_law);
  // The axis of a vector law's scalar term (x, y, z: 0, 1, 2).
  int ReadAxis(const YamlEntries& e, const YAML::Mark& mark,
               const std::string& p, bool* ok);
  // A scalar term of `type` from its parameters `e`; nullptr on a problem.
  std::shared_ptr<const ScalarTerm> ReadScalarTerm(const std::string& type,
                                                   const YamlEntries& e,
                                                   const YAML::Mark& mark,
                                                   const std::string& p,
                                                   bool* ok);
  std::shared_ptr<const ScalarTerm> ReadTransition(const std::string& type,
                                                   const YamlEntries& e,
                                                   const YAML::Mark& mark,
                                                   const std::string& p,
                                                   bool* ok);
  std::shared_ptr<const ScalarTerm> ReadTable(const std::string& file,
                                              const YAML::Mark& mark,
                                              const std::string& path);
  void ReadGeometricTerm(const std::string& type, const YAML::Node& params,
                         const YAML::Mark& mark, const std::string& p,
                         VectorLaw* law);
  void ReadLine(const YAML::Node& params, const YAML::Mark& mark,
                const std::string& p, VectorLaw* law);
  void ReadHelix(const YAML::Node& params, const YAML::Mark& mark,
                 const std::string& p, VectorLaw* law);
  void ReadCircle(const YAML::Node& params, const YAML::Mark& mark,
                  const std::string& p, VectorLaw* law);
  void ReadTurn(const YAML::Node& params, const YAML::Mark& mark,
                const std::string& p, VectorLaw* law);

  YamlReader& r_;
  double T_, V_;
  std::string directory_;
  double amplitude_;
  VectorLaw departures_;
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_LAW_READER_H_
