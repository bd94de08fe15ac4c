#version 450
// Conditions band-limited on their own lines (probabilities) and combined on a line at the mean
// (cli.mean_line_of_conditions): the kept && takes each probability as its likelier value.
float shade(vec2 p) {
    bool a = p.x > 3.0;
    bool b = p.y < 2.0;
    return (a && b) ? 1.0 : 0.0;
}
