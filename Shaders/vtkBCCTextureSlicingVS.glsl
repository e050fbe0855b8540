//VTK::System::Dec
// vtkBCCTextureSlicingMapper: one vertex of a slice polygon, in the volume's
// data coordinates (the fragment shader reconstructs there).
in vec3 vertexData;
uniform mat4 dataToClip;
out vec3 dataPos;

void main()
{
  dataPos = vertexData;
  gl_Position = dataToClip * vec4(vertexData, 1.0);
}
