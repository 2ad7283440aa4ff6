#version 300 es
// quad.glsl - one triangle that covers the canvas; the fragment shaders
// find their pixel from gl_FragCoord.
void main()
{
	vec2 v = vec2(float((gl_VertexID & 1) << 2) - 1.0,
	              float((gl_VertexID & 2) << 1) - 1.0);
	gl_Position = vec4(v, 0.0, 1.0);
}
