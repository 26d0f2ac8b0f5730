# GUI
