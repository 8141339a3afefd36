//VTK::System::Dec
// Pass 1 in PassOneMode SCALAR_SLICES, as the paper describes it: the trilinearly interpolated
// scalar of the slice, the culling function's opacity from a lookup table, the alpha test, and
// the first and last hit kept by GL_MIN blending.

uniform sampler3D scalars;        // normalized scalars
uniform sampler2D transfer;       // row 0: colour + opacity, row 1: culling opacity
uniform vec2 scalarToTable;       // table coordinate = x + y * texture value
uniform float alphaTestThreshold;

in vec3 textureCoord;
in vec3 worldPosition;

//VTK::Output::Dec

void main()
{
  float u = scalarToTable.x + scalarToTable.y * texture(scalars, textureCoord).r;
  float opacity = texture(transfer, vec2(u, 0.75)).r;
  if (opacity <= alphaTestThreshold)
  {
    discard;
  }
  gl_FragData[0] = vec4(gl_FragCoord.z, 1.0 - gl_FragCoord.z, 0.0, 0.0);
}
