// blc's rules that the instructions' records name (core_instructions.cpp, glsl_functions.cpp),
// beyond one runtime call and the integer rules (integer_rules.hpp); defined in blc_rules.cpp,
// beside the helpers they share.
#pragma once

#include "rules/rule_table.hpp"

namespace blc::rules::blc_rule {

// Core instructions.
extern const Handler negate;
extern const Handler sum;  // a + b, a - b
extern const Handler product;
extern const Handler quotient;
extern const Handler modulo;  // as fract, or over the integers
extern const Handler dotProduct;
extern const Handler vectorTimesScalar;
extern const Handler linearMap;     // a deterministic matrix times a vector
extern const Handler perComponent;  // constructs, extracts, inserts, shuffles, copies
extern const Handler mixture;       // select
extern const Handler probability;   // <, <=, >, >=
extern const Handler logical;       // and, or, not, ==, != of booleans
extern const Handler equality;      // == and != of floats

// GLSL.std.450 functions.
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
