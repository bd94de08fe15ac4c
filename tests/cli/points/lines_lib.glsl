// Included by lines.glsl: its line 5 holds the same expression as lines.glsl's line 5.
// --rule-at lines.glsl:5 must leave it alone, and lines_lib.glsl:5 take it alone.

float bump(float x) {
    return exp(-(x * x));
}
