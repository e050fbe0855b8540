// Lights of vtkBCCProjectedTetrahedraMapper (both stages, when shading), in
// eye space, colour x intensity, as vtkBCCVolumeMapperHelper collects them:
// lightVector is the unit direction towards a directional light, or the
// position of a point light (lightPositional).
uniform int lightCount;
uniform int lightPositional[8];
uniform vec3 lightVector[8];
uniform vec3 lightDiffuse[8];
uniform vec3 lightSpecular[8];
uniform float ambient;
uniform float diffuse;
uniform float specular;
uniform float specularPower;

// Unit direction from p towards light i; zero at a point light's position.
vec3 TowardsLight(int i, vec3 p)
{
  if (lightPositional[i] == 0)
  {
    return lightVector[i];
  }
  vec3 d = lightVector[i] - p;
  float len = length(d);
  return len > 0.0 ? d / len : vec3(0.0);
}
