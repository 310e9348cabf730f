# placeholder until the app tests land
