//VTK::System::Dec
// Scalar slices of vtkHybridVolumeMapper (pass 1 in PassOneMode SCALAR_SLICES, and the
// interactive preview): instance i is the quad through index plane firstSlice + i * sliceStep of
// the stack axis, covering the volume (paper section 2, Figures 1 and 2).

uniform mat4 indexToClip;  // voxel index space -> clip space
uniform vec4 eyeDepthPlane; // eye depth of index point p: dot(eyeDepthPlane, (p, 1))
uniform mat4 indexToWorld; // voxel index space -> world
uniform vec3 dims;         // voxel counts
uniform int stackAxis;     // 0, 1 or 2
uniform float firstSlice;  // index coordinate of instance 0 along the stack axis
uniform float sliceStep;   // index distance between consecutive instances (signed: draw order)
uniform float boxMargin;   // index units the volume's box reaches beyond the voxels (cell data)

out vec3 textureCoord;
out vec3 indexPosition; // for the kept region of cropping and clipping planes
out vec3 worldPosition;
out float eyeDepth; // linear in space: keeps its precision at any near and far planes

void main()
{
  int corner = gl_VertexID;
  float u = (corner == 1 || corner == 2 || corner == 4) ? 1.0 : 0.0;
  float v = (corner == 2 || corner == 4 || corner == 5) ? 1.0 : 0.0;
  int axisU = (stackAxis + 1) - 3 * ((stackAxis + 1) / 3);
  int axisV = (stackAxis + 2) - 3 * ((stackAxis + 2) / 3);
  vec3 p = vec3(0.0);
  p[stackAxis] = firstSlice + float(gl_InstanceID) * sliceStep;
  // Across the whole box: beyond the voxels (cell data's outer half cells) the texture clamps.
  p[axisU] = u * (dims[axisU] - 1.0 + 2.0 * boxMargin) - boxMargin;
  p[axisV] = v * (dims[axisV] - 1.0 + 2.0 * boxMargin) - boxMargin;
  // Texel centres hold the voxels: index i sits at (i + 1/2) / n.
  textureCoord = (p + 0.5) / dims;
  indexPosition = p;
  worldPosition = (indexToWorld * vec4(p, 1.0)).xyz;
  eyeDepth = dot(eyeDepthPlane, vec4(p, 1.0));
  gl_Position = indexToClip * vec4(p, 1.0);
}
