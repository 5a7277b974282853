# placeholder until the command line lands (issue 3)
