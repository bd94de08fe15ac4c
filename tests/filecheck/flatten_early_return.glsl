#version 450
// An early return becomes a select between the returned value and the rest of the function.
vec3 shade(vec2 p) {
    if (p.x < 0.0) {
        return vec3(1.0, 0.0, 0.0);
    }
    vec3 c = vec3(p, 0.5);
    return c * c;
}
// merge-return: shade's two returns store to one variable, which its single return reads.
// CHECK-LABEL: ; ---- after merge-return ----
// CHECK: [[RED:%[0-9]+]] = OpConstantComposite %v3float %float_1 %float_0 %float_0
// CHECK-LABEL: %shade_vf2_ = OpFunction
// CHECK-NOT: OpReturnValue
// CHECK: OpStore [[RESULT:%[0-9]+]] [[RED]]
// CHECK-NOT: OpReturnValue
// CHECK: [[PRODUCT:%[0-9]+]] = OpFMul %v3float
// CHECK-NOT: OpReturnValue
// CHECK: OpStore [[RESULT]] [[PRODUCT]]
// CHECK-NOT: OpReturnValue
// CHECK: [[RETURNED:%[0-9]+]] = OpLoad %v3float [[RESULT]]
// CHECK-NEXT: OpReturnValue [[RETURNED]]
// CHECK-NEXT: OpFunctionEnd
// flatten-branches, in the inlined function: no branch left, and the select takes red where the
// condition holds, else the product.
// CHECK-LABEL: ; ---- after flatten-branches ----
// CHECK: [[RED2:%[0-9]+]] = OpConstantComposite %v3float %float_1 %float_0 %float_0
// CHECK-LABEL: %main = OpFunction
// CHECK-NOT: OpBranch
// CHECK: [[COND:%[0-9]+]] = OpFOrdLessThan %bool {{%[0-9]+}} %float_0
// CHECK-NOT: OpBranch
// CHECK: [[REST:%[0-9]+]] = OpFMul %v3float
// CHECK-NOT: OpBranch
// CHECK: [[MASK:%[0-9]+]] = OpCompositeConstruct %v3bool [[COND]] [[COND]] [[COND]]
// CHECK-NOT: OpBranch
// CHECK: OpSelect %v3float [[MASK]] [[RED2]] [[REST]]
// CHECK-NOT: OpBranch
// CHECK: OpReturn
// CHECK-NEXT: OpFunctionEnd
// CHECK-LABEL: ; ---- after simplify-instructions ----
