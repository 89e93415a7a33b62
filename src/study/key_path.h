// The numbers of a YAML file by key path: the aircraft.<key.path> and
// maneuver.<key.path> parameters of a sweep (src/study/sweep_spec.h,
// docs/sweeps.md) read and patch the file's text at that key, so that the
// file's own loader reads the patched value with its own messages.
#ifndef IFD_STUDY_KEY_PATH_H_
#define IFD_STUDY_KEY_PATH_H_

#include <string>

namespace ifd {

// A key path: keys joined by dots, list items by [k] (from 0), e.g.
// flight_condition.airspeed_m_s or motion.position[1].cosine_bump.amplitude.
// False with *error if `key_path` is not of that form.
bool CheckKeyPath(const std::string& key_path, std::string* error);

// A YAML file's text (`what` names it in messages: "aircraft file",
// "maneuver file") with the plain number at `key_path` replaced by `value`,
// in place, so that line numbers of the loader's messages stay those of the
// file. False with *error if the key is absent (the message says what is
// there instead) or not a plain number on one line.
bool PatchYamlNumber(const std::string& text, const std::string& key_path,
                     double value, std::string* patched, std::string* error,
                     const std::string& what = "aircraft file");
// The plain number at `key_path`.
bool ReadYamlNumber(const std::string& text, const std::string& key_path,
                    double* value, std::string* error,
                    const std::string& what = "aircraft file");

}  // namespace ifd

#endif  // IFD_STUDY_KEY_PATH_H_
