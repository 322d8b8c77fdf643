height_gaits: {folder: gaits/heights_grid/m10, grid: gaits/heights_grid}
