#pragma once

// The factories of the registry's rows (method_registry.cpp), one method a file.

#include <memory>

#include "apfm/method_planner.h"
#include "apfm/parameters.h"
#include "apfm/planner.h"

namespace apfm {

// field_method.cpp: the APFM with its kernel, and the classic APF.
std::unique_ptr<MethodPlanner> makeFieldMethod(const Parameters& params);
std::unique_ptr<Planner> makeApfmFields(const Parameters& params);
std::unique_ptr<Planner> makeApfFields(const Parameters& params);
// dwa_planner.cpp, vfh_planner.cpp, ftg_planner.cpp, exec_planner.cpp
std::unique_ptr<MethodPlanner> makeDwaMethod(const Parameters& params);
std::unique_ptr<MethodPlanner> makeVfhMethod(const Parameters& params);
std::unique_ptr<MethodPlanner> makeFtgMethod(const Parameters& params);
std::unique_ptr<MethodPlanner> makeExecMethod(const Parameters& params);

/// The radius about the robot's origin that holds its footprint, padding included (m): a disc
/// robot's robot_width / 2, a polygon's farthest corner.
double robotRadiusM(const Parameters& params);

}  // namespace apfm
