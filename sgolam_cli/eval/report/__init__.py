"""`sgolam report`: what it reads of each run, its plots and the HTML page."""
