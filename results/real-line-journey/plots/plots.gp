# Campaign 'real-line-journey': run `gnuplot plots.gp` in this folder.

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "energy.png"
reset
set multiplot title "Energy J1 + J2 against leader.journey_time [s]: real-line-journey"
set xlabel "leader.journey_time [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 1 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
unset multiplot
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "energy.svg"
reset
set multiplot title "Energy J1 + J2 against leader.journey_time [s]: real-line-journey"
set xlabel "leader.journey_time [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 1 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
unset multiplot
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "convergence.png"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: real-line-journey"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "convergence.svg"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: real-line-journey"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1410.1, cobyla, J1 + J2 = 6336.871 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1410.1, cobyla, J1 + J2 = 6336.871 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1410.1, cobyla, J1 + J2 = 6336.871 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5465640086870196 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5465640086870196 to 5.19975,3.337290928630361 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.337290928630361 to 6.933,4.08107136868313 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.08107136868313 to 8.66625,4.823892797254559 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,4.823892797254559 to 10.3995,5.566714225825988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,5.566714225825988 to 12.13275,6.3095356543974175 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.3095356543974175 to 13.866,7.052357082968846 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.052357082968846 to 15.59925,7.795178511540275 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,7.795178511540275 to 17.3325,8.537999940111705 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,8.537999940111705 to 19.06575,9.280821368683132 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,9.280821368683132 to 20.799,10.02364279725456 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,10.02364279725456 to 22.53225,10.766464225825988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,10.766464225825988 to 24.2655,11.509285654397416 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,11.509285654397416 to 25.99875,12.252107082968845 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,12.252107082968845 to 27.732,12.994928511540273 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,12.994928511540273 to 29.46525,13.737749940111701 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,13.737749940111701 to 31.1985,14.480571368683128 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,14.480571368683128 to 32.93175,15.223392797254556 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,15.223392797254556 to 34.665,15.966214225825984 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,15.966214225825984 to 36.39825,16.709035654397415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,16.709035654397415 to 38.1315,17.451857082968843 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,17.451857082968843 to 39.86475,18.21500324740193 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,18.21500324740193 to 41.598,19.041750290715935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,19.041750290715935 to 43.33125,19.942162918760044 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,19.942162918760044 to 45.0645,20.927782179001454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,20.927782179001454 to 46.79775,22.013570181869195 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,22.013570181869195 to 48.531,23.501666666666665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1410.1, cobyla, J1 + J2 = 6336.871 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5465640086870196 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5465640086870196 to 5.19975,3.337290928630361 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.337290928630361 to 6.933,4.08107136868313 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.08107136868313 to 8.66625,4.823892797254559 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,4.823892797254559 to 10.3995,5.566714225825988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,5.566714225825988 to 12.13275,6.3095356543974175 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.3095356543974175 to 13.866,7.052357082968846 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.052357082968846 to 15.59925,7.795178511540275 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,7.795178511540275 to 17.3325,8.537999940111705 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,8.537999940111705 to 19.06575,9.280821368683132 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,9.280821368683132 to 20.799,10.02364279725456 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,10.02364279725456 to 22.53225,10.766464225825988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,10.766464225825988 to 24.2655,11.509285654397416 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,11.509285654397416 to 25.99875,12.252107082968845 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,12.252107082968845 to 27.732,12.994928511540273 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,12.994928511540273 to 29.46525,13.737749940111701 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,13.737749940111701 to 31.1985,14.480571368683128 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,14.480571368683128 to 32.93175,15.223392797254556 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,15.223392797254556 to 34.665,15.966214225825984 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,15.966214225825984 to 36.39825,16.709035654397415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,16.709035654397415 to 38.1315,17.451857082968843 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,17.451857082968843 to 39.86475,18.21500324740193 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,18.21500324740193 to 41.598,19.041750290715935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,19.041750290715935 to 43.33125,19.942162918760044 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,19.942162918760044 to 45.0645,20.927782179001454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,20.927782179001454 to 46.79775,22.013570181869195 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,22.013570181869195 to 48.531,23.501666666666665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-0831a55195ab426d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1477.2, cobyla, J1 + J2 = 6092.73 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1477.2, cobyla, J1 + J2 = 6092.73 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1477.2, cobyla, J1 + J2 = 6092.73 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5465640086870196 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5465640086870196 to 5.19975,3.345049874015913 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.345049874015913 to 6.933,4.130697352291317 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.130697352291317 to 8.66625,4.91634483056672 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,4.91634483056672 to 10.3995,5.701992308842124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,5.701992308842124 to 12.13275,6.487639787117528 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.487639787117528 to 13.866,7.273287265392932 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.273287265392932 to 15.59925,8.058934743668337 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.058934743668337 to 17.3325,8.84458222194374 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,8.84458222194374 to 19.06575,9.630229700219145 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,9.630229700219145 to 20.799,10.41587717849455 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,10.41587717849455 to 22.53225,11.201524656769955 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,11.201524656769955 to 24.2655,11.98717213504536 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,11.98717213504536 to 25.99875,12.772819613320763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,12.772819613320763 to 27.732,13.558467091596166 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,13.558467091596166 to 29.46525,14.344114569871572 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,14.344114569871572 to 31.1985,15.129762048146976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,15.129762048146976 to 32.93175,15.915409526422382 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,15.915409526422382 to 34.665,16.701057004697784 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,16.701057004697784 to 36.39825,17.48670448297319 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,17.48670448297319 to 38.1315,18.272351961248596 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,18.272351961248596 to 39.86475,19.072573504683696 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,19.072573504683696 to 41.598,19.938662659533087 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,19.938662659533087 to 43.33125,20.884428618514484 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,20.884428618514484 to 45.0645,21.92313830906606 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,21.92313830906606 to 46.79775,23.07229916222227 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,23.07229916222227 to 48.531,24.62 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1477.2, cobyla, J1 + J2 = 6092.73 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5465640086870196 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5465640086870196 to 5.19975,3.345049874015913 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.345049874015913 to 6.933,4.130697352291317 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.130697352291317 to 8.66625,4.91634483056672 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,4.91634483056672 to 10.3995,5.701992308842124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,5.701992308842124 to 12.13275,6.487639787117528 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.487639787117528 to 13.866,7.273287265392932 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.273287265392932 to 15.59925,8.058934743668337 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.058934743668337 to 17.3325,8.84458222194374 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,8.84458222194374 to 19.06575,9.630229700219145 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,9.630229700219145 to 20.799,10.41587717849455 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,10.41587717849455 to 22.53225,11.201524656769955 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,11.201524656769955 to 24.2655,11.98717213504536 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,11.98717213504536 to 25.99875,12.772819613320763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,12.772819613320763 to 27.732,13.558467091596166 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,13.558467091596166 to 29.46525,14.344114569871572 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,14.344114569871572 to 31.1985,15.129762048146976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,15.129762048146976 to 32.93175,15.915409526422382 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,15.915409526422382 to 34.665,16.701057004697784 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,16.701057004697784 to 36.39825,17.48670448297319 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,17.48670448297319 to 38.1315,18.272351961248596 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,18.272351961248596 to 39.86475,19.072573504683696 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,19.072573504683696 to 41.598,19.938662659533087 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,19.938662659533087 to 43.33125,20.884428618514484 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,20.884428618514484 to 45.0645,21.92313830906606 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,21.92313830906606 to 46.79775,23.07229916222227 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,23.07229916222227 to 48.531,24.62 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-56c83574a67ceb28-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1544.4, cobyla, J1 + J2 = 5884.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1544.4, cobyla, J1 + J2 = 5884.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1544.4, cobyla, J1 + J2 = 5884.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5465640086870196 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5465640086870196 to 5.19975,3.374661940248556 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.374661940248556 to 6.933,4.202419465447025 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.202419465447025 to 8.66625,5.0301769906454945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.0301769906454945 to 10.3995,5.857934515843963 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,5.857934515843963 to 12.13275,6.685692041042432 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.685692041042432 to 13.866,7.513449566240902 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.513449566240902 to 15.59925,8.34120709143937 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.34120709143937 to 17.3325,9.16896461663784 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,9.16896461663784 to 19.06575,9.996722141836308 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,9.996722141836308 to 20.799,10.824479667034778 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,10.824479667034778 to 22.53225,11.652237192233247 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,11.652237192233247 to 24.2655,12.479994717431715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,12.479994717431715 to 25.99875,13.307752242630185 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,13.307752242630185 to 27.732,14.135509767828655 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,14.135509767828655 to 29.46525,14.963267293027123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,14.963267293027123 to 31.1985,15.791024818225592 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,15.791024818225592 to 32.93175,16.618782343424062 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,16.618782343424062 to 34.665,17.446539868622533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,17.446539868622533 to 36.39825,18.274297393821005 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,18.274297393821005 to 38.1315,19.102054919019473 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,19.102054919019473 to 39.86475,19.93915061901249 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,19.93915061901249 to 41.598,20.842335227718404 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,20.842335227718404 to 43.33125,21.83118507221832 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,21.83118507221832 to 45.0645,22.920807484422053 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,22.920807484422053 to 46.79775,24.13149229951908 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,24.13149229951908 to 48.531,25.740000000000002 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1544.4, cobyla, J1 + J2 = 5884.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5465640086870196 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5465640086870196 to 5.19975,3.374661940248556 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.374661940248556 to 6.933,4.202419465447025 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.202419465447025 to 8.66625,5.0301769906454945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.0301769906454945 to 10.3995,5.857934515843963 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,5.857934515843963 to 12.13275,6.685692041042432 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.685692041042432 to 13.866,7.513449566240902 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.513449566240902 to 15.59925,8.34120709143937 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.34120709143937 to 17.3325,9.16896461663784 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,9.16896461663784 to 19.06575,9.996722141836308 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,9.996722141836308 to 20.799,10.824479667034778 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,10.824479667034778 to 22.53225,11.652237192233247 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,11.652237192233247 to 24.2655,12.479994717431715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,12.479994717431715 to 25.99875,13.307752242630185 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,13.307752242630185 to 27.732,14.135509767828655 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,14.135509767828655 to 29.46525,14.963267293027123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,14.963267293027123 to 31.1985,15.791024818225592 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,15.791024818225592 to 32.93175,16.618782343424062 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,16.618782343424062 to 34.665,17.446539868622533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,17.446539868622533 to 36.39825,18.274297393821005 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,18.274297393821005 to 38.1315,19.102054919019473 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,19.102054919019473 to 39.86475,19.93915061901249 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,19.93915061901249 to 41.598,20.842335227718404 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,20.842335227718404 to 43.33125,21.83118507221832 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,21.83118507221832 to 45.0645,22.920807484422053 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,22.920807484422053 to 46.79775,24.13149229951908 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,24.13149229951908 to 48.531,25.740000000000002 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-ad13b6b900dbbeed-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1611.5, cobyla, J1 + J2 = 5704.391 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1611.5, cobyla, J1 + J2 = 5704.391 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1611.5, cobyla, J1 + J2 = 5704.391 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5509777269979375 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5509777269979375 to 5.19975,3.420141834807734 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.420141834807734 to 6.933,4.28930594261753 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.28930594261753 to 8.66625,5.158470050427327 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.158470050427327 to 10.3995,6.027634158237123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.027634158237123 to 12.13275,6.896798266046919 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.896798266046919 to 13.866,7.765962373856715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.765962373856715 to 15.59925,8.635126481666513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.635126481666513 to 17.3325,9.50429058947631 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,9.50429058947631 to 19.06575,10.373454697286109 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,10.373454697286109 to 20.799,11.242618805095905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,11.242618805095905 to 22.53225,12.111782912905703 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,12.111782912905703 to 24.2655,12.980947020715499 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,12.980947020715499 to 25.99875,13.850111128525297 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,13.850111128525297 to 27.732,14.719275236335095 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,14.719275236335095 to 29.46525,15.588439344144891 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,15.588439344144891 to 31.1985,16.45760345195469 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,16.45760345195469 to 32.93175,17.326767559764487 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,17.326767559764487 to 34.665,18.195931667574282 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,18.195931667574282 to 36.39825,19.06509577538408 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,19.06509577538408 to 38.1315,19.934259883193878 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,19.934259883193878 to 39.86475,20.80856025942699 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,20.80856025942699 to 41.598,21.747116711576037 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,21.747116711576037 to 43.33125,22.777353176884663 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,22.777353176884663 to 45.0645,23.916347493555396 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,23.916347493555396 to 46.79775,25.187443229175035 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,25.187443229175035 to 48.531,26.858333333333334 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1611.5, cobyla, J1 + J2 = 5704.391 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5509777269979375 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5509777269979375 to 5.19975,3.420141834807734 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.420141834807734 to 6.933,4.28930594261753 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.28930594261753 to 8.66625,5.158470050427327 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.158470050427327 to 10.3995,6.027634158237123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.027634158237123 to 12.13275,6.896798266046919 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,6.896798266046919 to 13.866,7.765962373856715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,7.765962373856715 to 15.59925,8.635126481666513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.635126481666513 to 17.3325,9.50429058947631 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,9.50429058947631 to 19.06575,10.373454697286109 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,10.373454697286109 to 20.799,11.242618805095905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,11.242618805095905 to 22.53225,12.111782912905703 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,12.111782912905703 to 24.2655,12.980947020715499 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,12.980947020715499 to 25.99875,13.850111128525297 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,13.850111128525297 to 27.732,14.719275236335095 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,14.719275236335095 to 29.46525,15.588439344144891 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,15.588439344144891 to 31.1985,16.45760345195469 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,16.45760345195469 to 32.93175,17.326767559764487 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,17.326767559764487 to 34.665,18.195931667574282 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,18.195931667574282 to 36.39825,19.06509577538408 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,19.06509577538408 to 38.1315,19.934259883193878 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,19.934259883193878 to 39.86475,20.80856025942699 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,20.80856025942699 to 41.598,21.747116711576037 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,21.747116711576037 to 43.33125,22.777353176884663 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,22.777353176884663 to 45.0645,23.916347493555396 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,23.916347493555396 to 46.79775,25.187443229175035 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,25.187443229175035 to 48.531,26.858333333333334 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-639fbda4b26918e8-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1678.7, cobyla, J1 + J2 = 5547.701 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1678.7, cobyla, J1 + J2 = 5547.701 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1678.7, cobyla, J1 + J2 = 5547.701 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.567256138191057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.567256138191057 to 5.19975,3.4774210826834997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.4774210826834997 to 6.933,4.387586027175943 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.387586027175943 to 8.66625,5.297750971668386 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.297750971668386 to 10.3995,6.207915916160829 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.207915916160829 to 12.13275,7.118080860653271 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.118080860653271 to 13.866,8.028245805145714 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.028245805145714 to 15.59925,8.938410749638159 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.938410749638159 to 17.3325,9.848575694130602 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,9.848575694130602 to 19.06575,10.758740638623046 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,10.758740638623046 to 20.799,11.66890558311549 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,11.66890558311549 to 22.53225,12.579070527607934 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,12.579070527607934 to 24.2655,13.489235472100377 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,13.489235472100377 to 25.99875,14.399400416592819 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,14.399400416592819 to 27.732,15.309565361085264 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,15.309565361085264 to 29.46525,16.219730305577706 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,16.219730305577706 to 31.1985,17.12989525007015 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,17.12989525007015 to 32.93175,18.040060194562592 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,18.040060194562592 to 34.665,18.950225139055032 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,18.950225139055032 to 36.39825,19.860390083547475 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,19.860390083547475 to 38.1315,20.770555028039915 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,20.770555028039915 to 39.86475,21.682809835083546 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,21.682809835083546 to 41.598,22.6552715043786 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,22.6552715043786 to 43.33125,23.72547109121972 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,23.72547109121972 to 45.0645,24.912595125402344 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,24.912595125402344 to 46.79775,26.24333725895957 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,26.24333725895957 to 48.531,27.978333333333335 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1678.7, cobyla, J1 + J2 = 5547.701 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.567256138191057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.567256138191057 to 5.19975,3.4774210826834997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.4774210826834997 to 6.933,4.387586027175943 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.387586027175943 to 8.66625,5.297750971668386 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.297750971668386 to 10.3995,6.207915916160829 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.207915916160829 to 12.13275,7.118080860653271 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.118080860653271 to 13.866,8.028245805145714 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.028245805145714 to 15.59925,8.938410749638159 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,8.938410749638159 to 17.3325,9.848575694130602 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,9.848575694130602 to 19.06575,10.758740638623046 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,10.758740638623046 to 20.799,11.66890558311549 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,11.66890558311549 to 22.53225,12.579070527607934 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,12.579070527607934 to 24.2655,13.489235472100377 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,13.489235472100377 to 25.99875,14.399400416592819 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,14.399400416592819 to 27.732,15.309565361085264 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,15.309565361085264 to 29.46525,16.219730305577706 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,16.219730305577706 to 31.1985,17.12989525007015 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,17.12989525007015 to 32.93175,18.040060194562592 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,18.040060194562592 to 34.665,18.950225139055032 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,18.950225139055032 to 36.39825,19.860390083547475 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,19.860390083547475 to 38.1315,20.770555028039915 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,20.770555028039915 to 39.86475,21.682809835083546 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,21.682809835083546 to 41.598,22.6552715043786 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,22.6552715043786 to 43.33125,23.72547109121972 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,23.72547109121972 to 45.0645,24.912595125402344 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,24.912595125402344 to 46.79775,26.24333725895957 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,26.24333725895957 to 48.531,27.978333333333335 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-9d1e0f04faef7f18-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1745.8, cobyla, J1 + J2 = 5410.436 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1745.8, cobyla, J1 + J2 = 5410.436 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1745.8, cobyla, J1 + J2 = 5410.436 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5928172844294233 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5928172844294233 to 5.19975,3.54357113582535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.54357113582535 to 6.933,4.494324987221277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.494324987221277 to 8.66625,5.445078838617204 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.445078838617204 to 10.3995,6.395832690013131 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.395832690013131 to 12.13275,7.3465865414090565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.3465865414090565 to 13.866,8.297340392804983 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.297340392804983 to 15.59925,9.24809424420091 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,9.24809424420091 to 17.3325,10.198848095596839 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,10.198848095596839 to 19.06575,11.149601946992766 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,11.149601946992766 to 20.799,12.100355798388694 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,12.100355798388694 to 22.53225,13.051109649784621 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,13.051109649784621 to 24.2655,14.001863501180548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,14.001863501180548 to 25.99875,14.952617352576477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,14.952617352576477 to 27.732,15.903371203972403 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,15.903371203972403 to 29.46525,16.854125055368332 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,16.854125055368332 to 31.1985,17.80487890676426 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,17.80487890676426 to 32.93175,18.755632758160186 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,18.755632758160186 to 34.665,19.706386609556112 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,19.706386609556112 to 36.39825,20.657140460952043 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,20.657140460952043 to 38.1315,21.60789431234797 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,21.60789431234797 to 39.86475,22.559003347909467 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,22.559003347909467 to 41.598,23.56389915449118 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,23.56389915449118 to 43.33125,24.67260804238645 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,24.67260804238645 to 45.0645,25.906556835215543 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,25.906556835215543 to 46.79775,27.296088272694625 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,27.296088272694625 to 48.531,29.096666666666668 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1745.8, cobyla, J1 + J2 = 5410.436 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.5928172844294233 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.5928172844294233 to 5.19975,3.54357113582535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.54357113582535 to 6.933,4.494324987221277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.494324987221277 to 8.66625,5.445078838617204 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.445078838617204 to 10.3995,6.395832690013131 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.395832690013131 to 12.13275,7.3465865414090565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.3465865414090565 to 13.866,8.297340392804983 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.297340392804983 to 15.59925,9.24809424420091 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,9.24809424420091 to 17.3325,10.198848095596839 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,10.198848095596839 to 19.06575,11.149601946992766 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,11.149601946992766 to 20.799,12.100355798388694 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,12.100355798388694 to 22.53225,13.051109649784621 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,13.051109649784621 to 24.2655,14.001863501180548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,14.001863501180548 to 25.99875,14.952617352576477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,14.952617352576477 to 27.732,15.903371203972403 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,15.903371203972403 to 29.46525,16.854125055368332 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,16.854125055368332 to 31.1985,17.80487890676426 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,17.80487890676426 to 32.93175,18.755632758160186 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,18.755632758160186 to 34.665,19.706386609556112 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,19.706386609556112 to 36.39825,20.657140460952043 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,20.657140460952043 to 38.1315,21.60789431234797 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,21.60789431234797 to 39.86475,22.559003347909467 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,22.559003347909467 to 41.598,23.56389915449118 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,23.56389915449118 to 43.33125,24.67260804238645 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,24.67260804238645 to 45.0645,25.906556835215543 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,25.906556835215543 to 46.79775,27.296088272694625 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,27.296088272694625 to 48.531,29.096666666666668 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-586f6a22975805b0-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1813, cobyla, J1 + J2 = 5289.02 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1813, cobyla, J1 + J2 = 5289.02 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1813, cobyla, J1 + J2 = 5289.02 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.625739828385562 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.625739828385562 to 5.19975,3.616873170221661 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.616873170221661 to 6.933,4.60800651205776 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.60800651205776 to 8.66625,5.59913985389386 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.59913985389386 to 10.3995,6.590273195729959 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.590273195729959 to 12.13275,7.581406537566058 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.581406537566058 to 13.866,8.572539879402159 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.572539879402159 to 15.59925,9.563673221238258 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,9.563673221238258 to 17.3325,10.554806563074358 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,10.554806563074358 to 19.06575,11.545939904910458 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,11.545939904910458 to 20.799,12.537073246746559 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,12.537073246746559 to 22.53225,13.528206588582659 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,13.528206588582659 to 24.2655,14.51933993041876 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,14.51933993041876 to 25.99875,15.51047327225486 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,15.51047327225486 to 27.732,16.50160661409096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,16.50160661409096 to 29.46525,17.492739955927057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,17.492739955927057 to 31.1985,18.483873297763157 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,18.483873297763157 to 32.93175,19.475006639599254 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,19.475006639599254 to 34.665,20.46613998143535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,20.46613998143535 to 36.39825,21.45727332327145 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,21.45727332327145 to 38.1315,22.448406665107548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,22.448406665107548 to 39.86475,23.43954000694365 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,23.43954000694365 to 41.598,24.475642881098704 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,24.475642881098704 to 43.33125,25.62157640747234 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,25.62157640747234 to 45.0645,26.901224699567262 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,26.901224699567262 to 46.79775,28.348899040755622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,28.348899040755622 to 48.531,30.216666666666665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1813, cobyla, J1 + J2 = 5289.02 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6330810910279208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6330810910279208 to 3.4665,2.625739828385562 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.625739828385562 to 5.19975,3.616873170221661 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.616873170221661 to 6.933,4.60800651205776 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.60800651205776 to 8.66625,5.59913985389386 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.59913985389386 to 10.3995,6.590273195729959 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.590273195729959 to 12.13275,7.581406537566058 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.581406537566058 to 13.866,8.572539879402159 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.572539879402159 to 15.59925,9.563673221238258 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,9.563673221238258 to 17.3325,10.554806563074358 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,10.554806563074358 to 19.06575,11.545939904910458 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,11.545939904910458 to 20.799,12.537073246746559 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,12.537073246746559 to 22.53225,13.528206588582659 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,13.528206588582659 to 24.2655,14.51933993041876 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,14.51933993041876 to 25.99875,15.51047327225486 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,15.51047327225486 to 27.732,16.50160661409096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,16.50160661409096 to 29.46525,17.492739955927057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,17.492739955927057 to 31.1985,18.483873297763157 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,18.483873297763157 to 32.93175,19.475006639599254 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,19.475006639599254 to 34.665,20.46613998143535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,20.46613998143535 to 36.39825,21.45727332327145 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,21.45727332327145 to 38.1315,22.448406665107548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,22.448406665107548 to 39.86475,23.43954000694365 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,23.43954000694365 to 41.598,24.475642881098704 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,24.475642881098704 to 43.33125,25.62157640747234 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,25.62157640747234 to 45.0645,26.901224699567262 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,26.901224699567262 to 46.79775,28.348899040755622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,28.348899040755622 to 48.531,30.216666666666665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-343e0c816ee5aca6-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1880.1, cobyla, J1 + J2 = 5181.306 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1880.1, cobyla, J1 + J2 = 5181.306 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1880.1, cobyla, J1 + J2 = 5181.306 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6332442178757376 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6332442178757376 to 3.4665,2.664486923859635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.664486923859635 to 5.19975,3.695729629843533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.695729629843533 to 6.933,4.726972335827431 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.726972335827431 to 8.66625,5.7582150418113285 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.7582150418113285 to 10.3995,6.789457747795226 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.789457747795226 to 12.13275,7.820700453779124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.820700453779124 to 13.866,8.851943159763021 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.851943159763021 to 15.59925,9.88318586574692 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,9.88318586574692 to 17.3325,10.914428571730818 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,10.914428571730818 to 19.06575,11.945671277714718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,11.945671277714718 to 20.799,12.976913983698616 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,12.976913983698616 to 22.53225,14.008156689682515 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,14.008156689682515 to 24.2655,15.039399395666413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,15.039399395666413 to 25.99875,16.07064210165031 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,16.07064210165031 to 27.732,17.10188480763421 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,17.10188480763421 to 29.46525,18.133127513618106 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,18.133127513618106 to 31.1985,19.164370219602006 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,19.164370219602006 to 32.93175,20.195612925585905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,20.195612925585905 to 34.665,21.2268556315698 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,21.2268556315698 to 36.39825,22.258098337553697 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,22.258098337553697 to 38.1315,23.289341043537597 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,23.289341043537597 to 39.86475,24.320583749521496 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,24.320583749521496 to 41.598,25.387803745069974 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,25.387803745069974 to 43.33125,26.569600906209022 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,26.569600906209022 to 45.0645,27.893703395466293 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,27.893703395466293 to 46.79775,29.39870515889096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,29.39870515889096 to 48.531,31.334999999999997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6, leader.journey_time = 1880.1, cobyla, J1 + J2 = 5181.306 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 1.73325, graph 0 to 1.73325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 3.4665, graph 0 to 3.4665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.19975, graph 0 to 5.19975, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6.933, graph 0 to 6.933, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8.66625, graph 0 to 8.66625, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.3995, graph 0 to 10.3995, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.13275, graph 0 to 12.13275, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 13.866, graph 0 to 13.866, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15.59925, graph 0 to 15.59925, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.3325, graph 0 to 17.3325, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 19.06575, graph 0 to 19.06575, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20.799, graph 0 to 20.799, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22.53225, graph 0 to 22.53225, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24.2655, graph 0 to 24.2655, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 25.99875, graph 0 to 25.99875, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 27.732, graph 0 to 27.732, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 29.46525, graph 0 to 29.46525, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 31.1985, graph 0 to 31.1985, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32.93175, graph 0 to 32.93175, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34.665, graph 0 to 34.665, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36.39825, graph 0 to 36.39825, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38.1315, graph 0 to 38.1315, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 39.86475, graph 0 to 39.86475, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 41.598, graph 0 to 41.598, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 43.33125, graph 0 to 43.33125, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 45.0645, graph 0 to 45.0645, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46.79775, graph 0 to 46.79775, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 1.73325,1.6332442178757376 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 1.73325,1.6332442178757376 to 3.4665,2.664486923859635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 3.4665,2.664486923859635 to 5.19975,3.695729629843533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 5.19975,3.695729629843533 to 6.933,4.726972335827431 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 6.933,4.726972335827431 to 8.66625,5.7582150418113285 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 8.66625,5.7582150418113285 to 10.3995,6.789457747795226 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 10.3995,6.789457747795226 to 12.13275,7.820700453779124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 12.13275,7.820700453779124 to 13.866,8.851943159763021 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 13.866,8.851943159763021 to 15.59925,9.88318586574692 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 15.59925,9.88318586574692 to 17.3325,10.914428571730818 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 17.3325,10.914428571730818 to 19.06575,11.945671277714718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 19.06575,11.945671277714718 to 20.799,12.976913983698616 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 20.799,12.976913983698616 to 22.53225,14.008156689682515 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 22.53225,14.008156689682515 to 24.2655,15.039399395666413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 24.2655,15.039399395666413 to 25.99875,16.07064210165031 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 25.99875,16.07064210165031 to 27.732,17.10188480763421 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 27.732,17.10188480763421 to 29.46525,18.133127513618106 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 29.46525,18.133127513618106 to 31.1985,19.164370219602006 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 31.1985,19.164370219602006 to 32.93175,20.195612925585905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 32.93175,20.195612925585905 to 34.665,21.2268556315698 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 34.665,21.2268556315698 to 36.39825,22.258098337553697 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 36.39825,22.258098337553697 to 38.1315,23.289341043537597 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 38.1315,23.289341043537597 to 39.86475,24.320583749521496 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 39.86475,24.320583749521496 to 41.598,25.387803745069974 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 25 rectangle from 41.598,25.387803745069974 to 43.33125,26.569600906209022 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 26 rectangle from 43.33125,26.569600906209022 to 45.0645,27.893703395466293 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 27 rectangle from 45.0645,27.893703395466293 to 46.79775,29.39870515889096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 28 rectangle from 46.79775,29.39870515889096 to 48.531,31.334999999999997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 29 rectangle from 0,10 to 1.73325,11.633244743367023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 1.73325,11.633244743367023 to 3.4665,12.664503861201739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 3.4665,12.664503861201739 to 5.19975,13.695762979036454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 5.19975,13.695762979036454 to 6.933,14.727022096871169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 6.933,14.727022096871169 to 8.66625,15.758281214705883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 8.66625,15.758281214705883 to 10.3995,16.7895403325406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 10.3995,16.7895403325406 to 12.13275,17.820799450375315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 12.13275,17.820799450375315 to 13.866,18.85205856821003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 13.866,18.85205856821003 to 15.59925,19.88331768604474 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 15.59925,19.88331768604474 to 17.3325,20.914576803879456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 17.3325,20.914576803879456 to 19.06575,21.945835921714167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 19.06575,21.945835921714167 to 20.799,22.97709503954888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 20.799,22.97709503954888 to 22.53225,24.008354157383597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 22.53225,24.008354157383597 to 24.2655,25.039613275218308 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 24.2655,25.039613275218308 to 25.99875,26.070872393053023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 25.99875,26.070872393053023 to 27.732,27.102131510887734 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 27.732,27.102131510887734 to 29.46525,28.13339062872245 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 29.46525,28.13339062872245 to 31.1985,29.164649746557163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 47 rectangle from 31.1985,29.164649746557163 to 32.93175,30.195908864391875 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 48 rectangle from 32.93175,30.195908864391875 to 34.665,31.22716798222659 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 49 rectangle from 34.665,31.22716798222659 to 36.39825,32.258427100061304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 50 rectangle from 36.39825,32.258427100061304 to 38.1315,33.28968621789601 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 51 rectangle from 38.1315,33.28968621789601 to 39.86475,34.32094533573073 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 52 rectangle from 39.86475,34.32094533573073 to 41.598,35.38817818262776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 53 rectangle from 41.598,35.38817818262776 to 43.33125,36.569989786824394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 54 rectangle from 43.33125,36.569989786824394 to 45.0645,37.894110265468704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 55 rectangle from 45.0645,37.894110265468704 to 46.79775,39.39913538703869 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 56 rectangle from 46.79775,39.39913538703869 to 48.531,41.33545861540536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-0934ecd9c1b16b71-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

