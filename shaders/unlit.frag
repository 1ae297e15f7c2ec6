in vec3 kolorek;
uniform float colorScale;  // 1: the lines' own colours; 0: black (a figure's outline behind them)
out vec4 fragColor;

void main() { fragColor = vec4(kolorek * colorScale, 1.0); }
