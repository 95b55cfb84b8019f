#pragma once
// Umbrella header: the whole asmkin core.

#include "asmkin/articulation.hpp"
#include "asmkin/batch.hpp"
#include "asmkin/chain.hpp"
#include "asmkin/cylinder_linkage.hpp"
#include "asmkin/cylinder_spec.hpp"
#include "asmkin/front_pitch_linkage.hpp"
#include "asmkin/joint_range.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/paper.hpp"
#include "asmkin/rear_pitch_linkage.hpp"
#include "asmkin/steer_linkage.hpp"
#include "asmkin/tolerance.hpp"
#include "asmkin/transforms.hpp"
#include "asmkin/transmission.hpp"
#include "asmkin/version.hpp"
