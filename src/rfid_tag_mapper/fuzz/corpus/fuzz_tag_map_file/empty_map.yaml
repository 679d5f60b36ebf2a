frame: odom
tags: []
