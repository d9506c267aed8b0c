"""Layout -> MJCF: the scene's bodies, materials, textures and fixtures."""
