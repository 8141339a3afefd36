//VTK::System::Dec
// Pass 1 of vtkHybridVolumeMapper: one instance per slab of bricks along the stack axis, drawn
// as a quad through the slab's centre plane (paper section 2, Figure 1: object-aligned slices).

uniform mat4 indexToClip;  // voxel index space -> clip space
uniform vec4 eyeDepthPlane; // eye depth of index point p: dot(eyeDepthPlane, (p, 1))
uniform vec3 dims;         // voxel counts
uniform int stackAxis;     // 0, 1 or 2: the axis most parallel to the viewing direction
uniform int brickSize;     // cells per brick edge (the slice distance, in voxels)
uniform vec3 textureScale; // index -> texture coordinates of the brick-range texture

out vec3 brickCoord;
out float eyeDepth; // linear in space: keeps its precision at any near and far planes

void main()
{
  // Two triangles per slice, corners from the vertex number.
  int corner = gl_VertexID;
  float u = (corner == 1 || corner == 2 || corner == 4) ? 1.0 : 0.0;
  float v = (corner == 2 || corner == 4 || corner == 5) ? 1.0 : 0.0;

  int cells = int(dims[stackAxis]) - 1;
  int first = gl_InstanceID * brickSize;
  float centre = 0.5 * float(first + min(first + brickSize, cells));

  int axisU = (stackAxis + 1) - 3 * ((stackAxis + 1) / 3);
  int axisV = (stackAxis + 2) - 3 * ((stackAxis + 2) / 3);
  // The quad reaches one brick beyond the volume on each side: a ray that enters or leaves
  // through a side face crosses the slab's centre plane outside the volume, within one brick of
  // it (its slope against the stack axis is at most 2). Texture coordinates clamp to the edge
  // bricks, whose dilated ranges cover what the ray meets inside.
  float margin = float(brickSize);
  vec3 p = vec3(0.0);
  p[stackAxis] = centre;
  p[axisU] = -margin + u * (dims[axisU] - 1.0 + 2.0 * margin);
  p[axisV] = -margin + v * (dims[axisV] - 1.0 + 2.0 * margin);

  brickCoord = p * textureScale;
  eyeDepth = dot(eyeDepthPlane, vec4(p, 1.0));
  gl_Position = indexToClip * vec4(p, 1.0);
}
