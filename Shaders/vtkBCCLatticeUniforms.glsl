//VTK::BCCLatticeUniforms::Dec
// The uniforms the GLSL reconstruction library (vtkBCCLatticeSampling.glsl
// and vtkBCCReconstruction*.glsl) expects its host to declare, for mappers
// that build their own program (the GPU ray caster declares them through
// VTK's custom uniforms instead). Meaning: see vtkBCCLatticeSampling.glsl.
uniform vec3 bccIndexScale;
uniform vec3 bccIndexOffset;
uniform int bccFirstParity;
uniform vec3 bccDoubledSpacing;
uniform float bccCosineLambda;
uniform vec2 bccBoxSplineMap; // the quintic's fixed-point coefficients (paired layout)
