// SPDX-License-Identifier: MIT
// The seed-style <Robot> registration parser on any element, for documents that embed robots
// (scenarios). The public iws_robot_def_parse is this on a document's root.
#pragma once
#include "iwsim/robot.h"
#include "iwxml/xml_doc.hpp"

namespace iws {

iws_status parse_robot_element(const XmlDoc& doc, pugi::xml_node robot, iws_robot_def* out,
                               int* has_pose, iws_error* err);

}  // namespace iws
