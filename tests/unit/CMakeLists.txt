# placeholder until the unit tests land
