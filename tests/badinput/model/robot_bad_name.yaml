name: "arm\"; rm -rf"
urdf: ok.urdf
