"""MultiON episodes: the model and files, the generator, the rules' checks and the MultiON format."""
