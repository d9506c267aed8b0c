"""Houses as layouts: procedural generation at Matterport3D scale, HouseExpo import, furniture."""
