//VTK::System::Dec
// Pass 1 in PassOneMode SCALAR_SLICES, as the paper describes it: the trilinearly interpolated
// scalar of the slice, the culling function's opacity from a lookup table, the alpha test, and
// the first and last hit kept by GL_MIN blending.

uniform sampler3D scalars;        // normalized scalars
uniform sampler2D transfer;       // row 0: colour + opacity, row 1: culling opacity
uniform vec2 scalarToTable;       // table coordinate = x + y * texture value
uniform float alphaTestThreshold;
uniform float keptMargin; // index units: a fragment counts where a kept point is this near

in vec3 textureCoord;
in vec3 indexPosition;
in vec3 worldPosition;

in float eyeDepth;

//VTK::Output::Dec
//HV::KeptRegion::Dec

void main()
{
  // Cropping and clipping planes: the material a slice stands for lies within its slab, so a
  // fragment is dropped only where no point that near is kept (the bounds stay conservative).
  if (!isKept(indexPosition, keptMargin))
  {
    discard;
  }
  float u = scalarToTable.x + scalarToTable.y * texture(scalars, textureCoord).r;
  // Non-finite voxels are uploaded far below the range (u < 0): empty space.
  if (!(u >= 0.0))
  {
    discard;
  }
  float opacity = texture(transfer, vec2(u, 0.75)).r;
  if (opacity <= alphaTestThreshold)
  {
    discard;
  }
  // Blended with GL_MIN: red keeps the nearest eye depth, green the farthest (negated).
  gl_FragData[0] = vec4(eyeDepth, -eyeDepth, 0.0, 0.0);
}
