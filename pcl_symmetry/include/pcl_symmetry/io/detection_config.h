#pragma once

/** \file detection_config.h  DetectionParameters as JSON: the --config file and --print-config
  * output of pcl_symmetry_detect.
  *
  * A config file is a JSON object whose keys are the dotted parameter names of
  * detection_parameters.h, either nested by stage or written out, or both mixed:
  *
  * \code
  * {
  *   "matching": {"epsilon": 0.8, "allow_reflections": false},
  *   "growing.method": "grid",
  *   "seed": 7
  * }
  * \endcode
  *
  * Keys the file does not name keep their value from the \a base parameters. Numbers are
  * checked for their type (a whole number for integer fields; 2e5 is one, 2.5 is not) and
  * their range, booleans must be true or false, "growing.method" one of "automatic",
  * "point_wise", "grid". */

#include <pcl_symmetry/detection/detection_parameters.h>
#include <pcl_symmetry/exports.h>

#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief One parameter a config file may set. */
struct PCL_SYMMETRY_EXPORT DetectionConfigKey
{
  /** Dotted name, "matching.epsilon". */
  std::string name;
  /** What the value must be: "number", "whole number", "true or false", "string". */
  std::string type;
  /** The accepted range ("[0, 1)", ">= 1") or values, empty when any value of the type is. */
  std::string range;
  /** One line: what the parameter does and its unit. */
  std::string description;
};

/** \return every key of the config format, in the order detectionConfigToJson () writes
  * them: normals, keypoints, graph, matching, growing, then seed and threads. */
PCL_SYMMETRY_EXPORT std::vector<DetectionConfigKey>
detectionConfigKeys ();

/** \brief Parse config text: \a base with the fields that \a text names overridden, then
  * checked with checkParameters ().
  *
  * \param[in] text a JSON object (see the file documentation)
  * \param[in] source the name that starts error messages (the file path)
  * \param[in] base the values of the fields the text does not name
  * \throws InputError, one line naming the source and the key:
  *         'config.json: "matching.epsilon": expected a number, got "abc"',
  *         'config.json: unknown key "matching.epsilonn" (did you mean "matching.epsilon"?)',
  *         'config.json: not valid JSON (...)', or the source followed by the message of the
  *         ParameterError thrown by checkParameters (). */
PCL_SYMMETRY_EXPORT DetectionParameters
detectionConfigFromJson (const std::string& text, const std::string& source,
                         const DetectionParameters& base = {});

/** \brief Read the config file \a path (see detectionConfigFromJson ()).
  * \throws InputError "<path>: <problem>" also for a missing, unreadable or empty file. */
PCL_SYMMETRY_EXPORT DetectionParameters
readDetectionConfig (const std::string& path, const DetectionParameters& base = {});

/** \brief Every field of \a parameters as pretty-printed JSON, nested by stage, keys in the
  * order of detectionConfigKeys (), ending with a newline. readDetectionConfig () reads it
  * back to the same parameters (doubles are written round-trip exact). */
PCL_SYMMETRY_EXPORT std::string
detectionConfigToJson (const DetectionParameters& parameters);

} // namespace pcl_symmetry
