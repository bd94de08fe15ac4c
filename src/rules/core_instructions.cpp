// The records of the core instructions. Integers are smoothed as floats (integer_rules.hpp).
#include "rules/core_instructions.hpp"

#include "rules/blc_handlers.hpp"
#include "rules/integer_rules.hpp"

namespace blc::rules {
namespace {

using spv::Op;

CoreInstruction rule(Rule blc) { return {blc, nullptr}; }
CoreInstruction none(const char* why) { return {std::nullopt, why}; }

constexpr char kInteger[] = "integer and bit operations, conversions";
constexpr char kBits[] =
    "bit operations (on floats, write mod(x, 2.0) for x & 1, floor(x / 2.0) for x >> 1, "
    "x * 2.0 for x << 1)";
constexpr char kDivision[] =
    "integer division (on floats, write floor(x / y) where x / y >= 0, ceil(x / y) where it is "
    "negative)";
constexpr char kMatrix[] = "products of matrices";
constexpr char kClassify[] = "classifying a float (NaN, infinity)";
constexpr char kIndexing[] = "indexing with a computed index";
constexpr char kReducing[] = "reducing a bool vector";

constexpr char kFloat[] = "the float instruction";
constexpr char kHalfApart[] = "probability, half an integer apart";
constexpr char kDifferenceZero[] = "probability of a difference of 0";

}  // namespace

const std::map<spv::Op, CoreInstruction>& coreInstructions() {
    using namespace blc_rule;
    static const std::map<Op, CoreInstruction> records = {
        {Op::OpFNegate, rule({"negate", true, 0, negate})},
        {Op::OpFAdd, rule({"sum", true, 1, sum, true})},
        {Op::OpFSub, rule({"sum", true, 1, sum, true})},
        {Op::OpFMul, rule({"product", true, 5, product, true})},
        {Op::OpFDiv, rule({"quotient", false, 8, quotient, true})},
        {Op::OpFMod,
         rule({"mod as fract (exact), or over the integers (approximate)", false, 60, modulo})},
        {Op::OpDot, rule({"dot product", true, 6, dotProduct, true})},
        {Op::OpVectorTimesScalar, rule({"product", true, 5, vectorTimesScalar, true})},
        {Op::OpMatrixTimesVector, rule({"linear map", true, 6, linearMap})},
        {Op::OpVectorTimesMatrix, rule({"linear map", true, 6, linearMap})},
        {Op::OpCompositeConstruct, rule({"per component", true, 1, perComponent})},
        {Op::OpCompositeExtract, rule({"per component", true, 1, perComponent})},
        {Op::OpCompositeInsert, rule({"per component", true, 1, perComponent})},
        {Op::OpVectorShuffle, rule({"per component", true, 1, perComponent})},
        {Op::OpCopyObject, rule({"per component", true, 1, perComponent})},
        {Op::OpSelect, rule({"mixture", true, 8, mixture})},
        {Op::OpFOrdLessThan, rule({"probability", true, 20, probability})},
        {Op::OpFOrdGreaterThan, rule({"probability", true, 20, probability})},
        {Op::OpFOrdLessThanEqual, rule({"probability", true, 20, probability})},
        {Op::OpFOrdGreaterThanEqual, rule({"probability", true, 20, probability})},
        {Op::OpFUnordLessThan, rule({"probability", true, 20, probability})},
        {Op::OpFUnordGreaterThan, rule({"probability", true, 20, probability})},
        {Op::OpFUnordLessThanEqual, rule({"probability", true, 20, probability})},
        {Op::OpFUnordGreaterThanEqual, rule({"probability", true, 20, probability})},
        {Op::OpLogicalAnd, rule({"independent conjunction", false, 3, logical})},
        {Op::OpLogicalOr, rule({"independent disjunction", false, 4, logical})},
        {Op::OpLogicalNot, rule({"complement", true, 2, logical})},
        {Op::OpLogicalEqual, rule({"independent equality", false, 6, logical})},
        {Op::OpLogicalNotEqual, rule({"independent equality", false, 6, logical})},
        {Op::OpFOrdEqual, rule({"probability 0", true, 4, equality})},
        {Op::OpFUnordEqual, rule({"probability 0", true, 4, equality})},
        {Op::OpFOrdNotEqual, rule({"probability 1", true, 4, equality})},
        {Op::OpFUnordNotEqual, rule({"probability 1", true, 4, equality})},

        {Op::OpIAdd, rule({kFloat, true, 1, integerArithmetic})},
        {Op::OpISub, rule({kFloat, true, 1, integerArithmetic})},
        {Op::OpIMul, rule({kFloat, true, 5, integerArithmetic})},
        {Op::OpSNegate, rule({kFloat, true, 0, integerArithmetic})},
        {Op::OpSMod, rule({kFloat, false, 60, integerArithmetic})},
        {Op::OpUMod, rule({kFloat, false, 60, integerArithmetic})},
        {Op::OpSLessThan, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpSLessThanEqual, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpSGreaterThan, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpSGreaterThanEqual, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpULessThan, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpULessThanEqual, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpUGreaterThan, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpUGreaterThanEqual, rule({kHalfApart, true, 21, integerComparison})},
        {Op::OpIEqual, rule({kDifferenceZero, true, 45, integerEquality})},
        {Op::OpINotEqual, rule({kDifferenceZero, true, 45, integerEquality})},
        {Op::OpConvertFToS, rule({"the integer-valued float itself", true, 0, toInteger})},
        {Op::OpConvertFToU, rule({"the integer-valued float itself", true, 0, toInteger})},
        {Op::OpConvertSToF, rule({"the integer's float moments", true, 0, toFloat})},
        {Op::OpConvertUToF, rule({"the integer's float moments", true, 0, toFloat})},

        {Op::OpUConvert, none(kInteger)},
        {Op::OpSConvert, none(kInteger)},
        {Op::OpFConvert, none(kInteger)},
        {Op::OpQuantizeToF16, none(kInteger)},
        {Op::OpBitcast, none(kInteger)},
        {Op::OpConvertPtrToU, none(kInteger)},
        {Op::OpConvertUToPtr, none(kInteger)},
        {Op::OpSatConvertSToU, none(kInteger)},
        {Op::OpSatConvertUToS, none(kInteger)},
        {Op::OpPtrCastToGeneric, none(kInteger)},
        {Op::OpGenericCastToPtr, none(kInteger)},
        {Op::OpGenericCastToPtrExplicit, none(kInteger)},
        {Op::OpIAddCarry, none(kInteger)},
        {Op::OpISubBorrow, none(kInteger)},
        {Op::OpUMulExtended, none(kInteger)},
        {Op::OpSMulExtended, none(kInteger)},
        {Op::OpUDiv, none(kDivision)},
        {Op::OpSDiv, none(kDivision)},
        {Op::OpSRem,
         none("the remainder of a truncated integer quotient (write mod(x, y) on floats)")},
        {Op::OpFRem,
         none("the remainder of a truncated quotient (write mod() for a periodic value)")},
        {Op::OpShiftRightLogical, none(kBits)},
        {Op::OpShiftRightArithmetic, none(kBits)},
        {Op::OpShiftLeftLogical, none(kBits)},
        {Op::OpBitwiseOr, none(kBits)},
        {Op::OpBitwiseXor, none(kBits)},
        {Op::OpBitwiseAnd, none(kBits)},
        {Op::OpNot, none(kBits)},
        {Op::OpBitFieldInsert, none(kBits)},
        {Op::OpBitFieldSExtract, none(kBits)},
        {Op::OpBitFieldUExtract, none(kBits)},
        {Op::OpBitReverse, none(kBits)},
        {Op::OpBitCount, none(kBits)},
        {Op::OpTranspose, none(kMatrix)},
        {Op::OpMatrixTimesScalar, none(kMatrix)},
        {Op::OpMatrixTimesMatrix, none(kMatrix)},
        {Op::OpOuterProduct, none(kMatrix)},
        {Op::OpIsFinite, none(kClassify)},
        {Op::OpIsNormal, none(kClassify)},
        {Op::OpSignBitSet, none(kClassify)},
        {Op::OpLessOrGreater, none(kClassify)},
        {Op::OpOrdered, none(kClassify)},
        {Op::OpUnordered, none(kClassify)},
        {Op::OpIsNan, none(kClassify)},
        {Op::OpIsInf, none(kClassify)},
        {Op::OpVectorExtractDynamic, none(kIndexing)},
        {Op::OpVectorInsertDynamic, none(kIndexing)},
        {Op::OpAny, none(kReducing)},
        {Op::OpAll, none(kReducing)},
    };
    return records;
}

const CoreInstruction* coreInstruction(spv::Op op) {
    const auto r = coreInstructions().find(op);
    return r == coreInstructions().end() ? nullptr : &r->second;
}

}  // namespace blc::rules
