// blc's rules of the GLSL.std.450 functions that are more than one runtime call, for the
// records that name them (glsl_functions.cpp); defined in blc_rules.cpp beside the helpers they
// share with the core instructions' rules.
#pragma once

#include "rules/rule_table.hpp"

namespace blc::rules::blc_rule {

extern const Handler fma;             // product and sum
extern const Handler exponential;     // exp(k x^2) exactly, else log-normal or truncated
extern const Handler absolute;        // folded normal, or over the periods of fract
extern const Handler fract;           // erf sum or Fourier series, or the box on a range
extern const Handler constantFactor;  // degrees, radians
extern const Handler squareRoot;
extern const Handler power;
extern const Handler step;
extern const Handler maximum;  // max and min, Clark's
extern const Handler mix;
extern const Handler length;
extern const Handler distance;
extern const Handler cross;
extern const Handler reflect;
extern const Handler faceForward;
extern const Handler refraction;
extern const Handler normalize;
extern const Handler atan2;

}  // namespace blc::rules::blc_rule
